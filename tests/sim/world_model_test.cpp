// The robot's collision model of worlds/kitchen.yaml: every piece present by name, and distances
// and witness points worked out by hand from the world file's numbers.
#include "ajar/sim/world_model.h"

#include <gtest/gtest.h>

#include "ajar/config/world_file.h"
#include "test_shapes.h"
#include "test_worlds.h"

namespace ajar::sim {

using config::FurnitureSpec;
using config::LoadWorldFile;
using config::WorldSpec;

namespace {

constexpr double kTol = 1e-6;

using test_support::At;
using test_support::Sphere;

class KitchenModelTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    kitchen_ = new WorldSpec(LoadWorldFile(testing::KitchenWorldPath()));
    model_ = new geometry::CollisionWorld(BuildCollisionWorld(*kitchen_));
  }
  static void TearDownTestSuite() {
    delete model_;
    delete kitchen_;
  }
  // The nearest object to a sphere of `radius` at p_WQ.
  static geometry::WorldDistance Nearest(double radius, double x, double y, double z) {
    const auto d = model_->SignedDistance(Sphere(radius), At(x, y, z));
    EXPECT_TRUE(d);
    return d.value_or(geometry::WorldDistance{});
  }
  static void ExpectPoint(const Eigen::Vector3d& expected, const Eigen::Vector3d& actual,
                          const char* what) {
    EXPECT_LT((expected - actual).norm(), kTol)
        << what << ": expected " << expected.transpose() << ", got " << actual.transpose();
  }
  static WorldSpec* kitchen_;
  static geometry::CollisionWorld* model_;
};
WorldSpec* KitchenModelTest::kitchen_ = nullptr;
geometry::CollisionWorld* KitchenModelTest::model_ = nullptr;

TEST_F(KitchenModelTest, HoldsEveryFurniturePieceAndMechanismByName) {
  size_t shapes = kitchen_->furniture.size();
  for (const auto& piece : kitchen_->furniture)
    EXPECT_TRUE(model_->FindObject("furniture/" + piece.name)) << piece.name;
  for (const auto& mechanism : kitchen_->mechanisms) {
    EXPECT_TRUE(model_->FindObject("mechanism/" + mechanism.name)) << mechanism.name;
    shapes += mechanism.shapes.size() + (mechanism.handle_shape ? 1 : 0);
  }
  EXPECT_EQ(model_->num_objects(),
            static_cast<int>(kitchen_->furniture.size() + kitchen_->mechanisms.size()));
  EXPECT_EQ(model_->num_shapes(), static_cast<int>(shapes));
  // The shipped kitchen: 6 pieces, the URDF cabinet's carcass, 10 mechanisms, all with handles.
  EXPECT_EQ(model_->num_objects(), 17);
  EXPECT_TRUE(model_->FindObject("furniture/cupboard_right/carcass"));
  EXPECT_TRUE(model_->FindObject("mechanism/crank"));
  EXPECT_FALSE(model_->FindObject("crank"));
}

TEST_F(KitchenModelTest, SphereInFrontOfTheLeftCupboardDoor) {
  // The door's front face is at x = 0.82 - 0.01, for y in [-0.05, 0.45] and z in [0.25, 0.85];
  // its handle bar (x 0.75, y 0) is 0.33 m away from this sphere.
  const auto d = Nearest(0.05, 0.5, 0.3, 0.55);
  EXPECT_EQ(d.object_name, "mechanism/cupboard_left");
  EXPECT_NEAR(d.distance_m, 0.81 - 0.5 - 0.05, kTol);
  ExpectPoint({0.81, 0.3, 0.55}, d.p_W_on_world, "on the door");
  ExpectPoint({0.55, 0.3, 0.55}, d.p_W_on_query, "on the sphere");
}

TEST_F(KitchenModelTest, SphereAboveTheMicrowaveCarcass) {
  // The carcass's top is at z = 0.72 + 0.135 for x in [-0.08, 0.27], y in [0.765, 1.065].
  const auto d = Nearest(0.05, 0.095, 0.95, 1.0);
  EXPECT_EQ(d.object_name, "furniture/microwave_carcass");
  EXPECT_NEAR(d.distance_m, 1.0 - 0.05 - 0.855, kTol);
  ExpectPoint({0.095, 0.95, 0.855}, d.p_W_on_world, "on the carcass");
  ExpectPoint({0.095, 0.95, 0.95}, d.p_W_on_query, "on the sphere");
}

TEST_F(KitchenModelTest, UrdfCabinetCarcassAndDoorAreWhereTheUrdfAndPosePutThem) {
  // The cabinet's frame F at (0.82, -0.35, 0.55), turned 180 degrees about z. The carcass box
  // (0.40 x 0.50 x 0.60) is centred at x_F = -0.215: in W at x = 1.035, its top at z = 0.85.
  const auto carcass = Nearest(0.05, 1.035, -0.35, 1.0);
  EXPECT_EQ(carcass.object_name, "furniture/cupboard_right/carcass");
  EXPECT_NEAR(carcass.distance_m, 0.1, kTol);
  ExpectPoint({1.035, -0.35, 0.85}, carcass.p_W_on_world, "on the carcass");
  // The door panel is centred on F, its front face at x_F = +0.01: in W at x = 0.81, for y in
  // [-0.6, -0.1]. (At this height the sash and both handles are farther.)
  const auto door = Nearest(0.05, 0.5, -0.45, 0.75);
  EXPECT_EQ(door.object_name, "mechanism/cupboard_right");
  EXPECT_NEAR(door.distance_m, 0.26, kTol);
  ExpectPoint({0.81, -0.45, 0.75}, door.p_W_on_world, "on the door");
  ExpectPoint({0.55, -0.45, 0.75}, door.p_W_on_query, "on the sphere");
}

TEST_F(KitchenModelTest, TheCrankKnobIsPartOfTheCrank) {
  // The knob: radius 0.015, 0.06 long along x, centred at (-0.565, -0.25, 0.62); its end cap at
  // x = -0.535. Without it the wheel's face (x = -0.585) would be nearest, 0.075 m away.
  const auto d = Nearest(0.01, -0.50, -0.25, 0.62);
  EXPECT_EQ(d.object_name, "mechanism/crank");
  EXPECT_NEAR(d.distance_m, 0.025, kTol);
  ExpectPoint({-0.535, -0.25, 0.62}, d.p_W_on_world, "on the knob's cap");
  ExpectPoint({-0.51, -0.25, 0.62}, d.p_W_on_query, "on the sphere");
  const geometry::WorldShape& knob = model_->shape(d.shape_index);
  EXPECT_EQ(knob.shape.kind, geometry::CollisionShape::Kind::kCylinder);
  EXPECT_DOUBLE_EQ(knob.shape.radius_m, 0.015);
}

TEST_F(KitchenModelTest, TheRobotsPlaceIsClear) {
  // Nothing of the kitchen within 0.3 m of the arm's base column (its base at the origin).
  EXPECT_FALSE(model_->Collides(Sphere(0.1), At(0, 0, 0.2), 0.2));
  EXPECT_TRUE(model_->Collides(Sphere(0.05), At(0.5, 0.3, 0.55), 0.27));  // the door is 0.26 away
}

// A piece marked unmodelled is the simulator's only: the model does not hold it, and a sphere
// where it stands sees the next thing out instead (the microwave carcass's top, z 0.855).
TEST_F(KitchenModelTest, AnUnmodelledPieceIsNotInTheModel) {
  WorldSpec world = *kitchen_;
  FurnitureSpec box;
  box.name = "unknown_box";
  box.X_WF.translation() = Eigen::Vector3d(0.095, 0.95, 1.0);
  box.shape.kind = geometry::CollisionShape::Kind::kBox;
  box.shape.box_size_m = Eigen::Vector3d(0.1, 0.1, 0.1);
  box.unmodelled = true;
  world.furniture.push_back(box);
  const geometry::CollisionWorld model = BuildCollisionWorld(world);
  EXPECT_FALSE(model.FindObject("furniture/unknown_box"));
  EXPECT_EQ(model.num_objects(), model_->num_objects());
  const auto d = model.SignedDistance(Sphere(0.05), At(0.095, 0.95, 1.0));
  ASSERT_TRUE(d);
  EXPECT_EQ(d->object_name, "furniture/microwave_carcass");
  EXPECT_NEAR(d->distance_m, 1.0 - 0.05 - 0.855, kTol);
  world.furniture.back().unmodelled = false;  // the same piece, known: the sphere is inside it
  const geometry::CollisionWorld knows = BuildCollisionWorld(world);
  EXPECT_TRUE(knows.FindObject("furniture/unknown_box"));
  EXPECT_EQ(knows.SignedDistance(Sphere(0.05), At(0.095, 0.95, 1.0))->object_name,
            "furniture/unknown_box");
}

}  // namespace
}  // namespace ajar::sim
