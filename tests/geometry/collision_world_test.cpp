// CollisionWorld against distances and witness points worked out by hand. FCL's answers are
// checked in full (witness points in W, on the right object, in penetration too): see STYLE.md on
// FCL issue 171.
#include "ajar/geometry/collision_world.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "allocation_counter.h"
#include "test_shapes.h"

namespace ajar::geometry {
namespace {

using test_support::AllocationCounter;

// Separated distances and witness points come from closed forms or GJK to FCL's 1e-6 m tolerance,
// and so do penetration depths (EPA); EPA's witness points stray up to about 1.2e-4 m sideways
// (measured here) on curved shapes.
constexpr double kTol = 1e-6;
constexpr double kPenDepthTol = 1e-5;
constexpr double kPenTol = 5e-4;

using test_support::At;
using test_support::Box;
using test_support::Cylinder;
using test_support::Sphere;

Eigen::Isometry3d At(const Eigen::Vector3d& p, const Eigen::Matrix3d& R) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R;
  X.translation() = p;
  return X;
}

void ExpectPoint(const Eigen::Vector3d& expected, const Eigen::Vector3d& actual, double tol,
                 const char* what) {
  EXPECT_LT((expected - actual).norm(), tol)
      << what << ": expected " << expected.transpose() << ", got " << actual.transpose();
}

// A 1 x 2 x 3 m box at the origin, axis-aligned: faces at x = +-0.5, y = +-1, z = +-1.5.
CollisionWorld OneBox() {
  CollisionWorld world;
  world.AddShape("box", Box(1, 2, 3), Eigen::Isometry3d::Identity());
  return world;
}

TEST(CollisionWorldTest, SphereInFrontOfABoxFace) {
  const CollisionWorld world = OneBox();
  // Centre 0.3 m in front of the +x face: gap 0.3 - 0.1.
  const auto d = world.SignedDistance(Sphere(0.1), At(0.8, 0.2, 0.1));
  ASSERT_TRUE(d);
  EXPECT_NEAR(d->distance_m, 0.2, kTol);
  ExpectPoint({0.5, 0.2, 0.1}, d->p_W_on_world, kTol, "on the box");
  ExpectPoint({0.7, 0.2, 0.1}, d->p_W_on_query, kTol, "on the sphere");
  EXPECT_EQ(d->object_name, "box");
  EXPECT_EQ(d->object_index, 0);
  EXPECT_EQ(d->shape_index, 0);
}

// A distance wanted only below a bound: the same answer where it is below, nothing where no box
// comes that near.
TEST(CollisionWorldTest, SignedDistanceBelowABound) {
  CollisionWorld world;
  world.AddShape("near", Box(0.2, 0.2, 0.2), At(1.0, 0, 0));  // faces at x = 0.9 and 1.1
  world.AddShape("far", Box(0.2, 0.2, 0.2), At(-2.0, 0, 0));
  const Eigen::Isometry3d X_WQ = At(0.5, 0, 0);  // a sphere of 0.1: 0.3 from near, 2.3 from far
  const auto all = world.SignedDistance(Sphere(0.1), X_WQ);
  ASSERT_TRUE(all);
  EXPECT_NEAR(all->distance_m, 0.3, kTol);
  for (const double below : {0.31, 1.0, 5.0}) {
    const auto d = world.SignedDistanceBelow(Sphere(0.1), X_WQ, below);
    ASSERT_TRUE(d) << below;
    EXPECT_EQ(d->distance_m, all->distance_m) << below;
    EXPECT_EQ(d->object_name, "near");
  }
  // The query's box is 0.3 from near's: below 0.25 no shape is a candidate.
  EXPECT_FALSE(world.SignedDistanceBelow(Sphere(0.1), X_WQ, 0.25));
}

TEST(CollisionWorldTest, SphereOffABoxCorner) {
  const CollisionWorld world = OneBox();
  // The corner (0.5, 1, 1.5); the centre 0.3 m from it along (1, 1, 1)/sqrt(3).
  const Eigen::Vector3d corner(0.5, 1, 1.5);
  const Eigen::Vector3d n = Eigen::Vector3d(1, 1, 1).normalized();
  const auto d = world.SignedDistance(Sphere(0.1), At(corner + 0.3 * n, Eigen::Matrix3d::Identity()));
  ASSERT_TRUE(d);
  EXPECT_NEAR(d->distance_m, 0.2, kTol);
  ExpectPoint(corner, d->p_W_on_world, kTol, "on the box");
  ExpectPoint(corner + 0.2 * n, d->p_W_on_query, kTol, "on the sphere");
}

// The frames test: a box with a pose far from identity. FCL once returned witness points in the
// objects' own frames; here they must be in W.
TEST(CollisionWorldTest, WitnessPointsAreInWorldForARotatedTranslatedObject) {
  const Eigen::Isometry3d X_WS =
      At(Eigen::Vector3d(10, -20, 30),
         Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix());
  CollisionWorld world;
  world.AddShape("tilted", Box(1, 2, 3), X_WS);
  // In S: the sphere's centre 0.3 m in front of the +x face at (0.5, 0.3, 0.4).
  const Eigen::Vector3d p_SQ(0.8, 0.3, 0.4);
  const auto d = world.SignedDistance(Sphere(0.1), At(X_WS * p_SQ, Eigen::Matrix3d::Identity()));
  ASSERT_TRUE(d);
  EXPECT_NEAR(d->distance_m, 0.2, kTol);
  ExpectPoint(X_WS * Eigen::Vector3d(0.5, 0.3, 0.4), d->p_W_on_world, kTol, "on the box");
  ExpectPoint(X_WS * Eigen::Vector3d(0.7, 0.3, 0.4), d->p_W_on_query, kTol, "on the sphere");
  EXPECT_NEAR(world.shape(0).X_WS.translation().x(), 10, 0);
}

// A cylinder of radius 0.5 m, 1 m long, its axis along W's x (S's z), centred at (1, 2, 3).
CollisionWorld OneCylinderAlongX() {
  CollisionWorld world;
  world.AddShape("cylinder", Cylinder(0.5, 1),
                 At(Eigen::Vector3d(1, 2, 3),
                    Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix()));
  return world;
}

TEST(CollisionWorldTest, SphereBesideACylinder) {
  const CollisionWorld world = OneCylinderAlongX();
  const auto d = world.SignedDistance(Sphere(0.1), At(1.2, 2, 3.8));  // 0.3 m above the side
  ASSERT_TRUE(d);
  EXPECT_NEAR(d->distance_m, 0.2, kTol);
  ExpectPoint({1.2, 2, 3.5}, d->p_W_on_world, kTol, "on the cylinder");
  ExpectPoint({1.2, 2, 3.7}, d->p_W_on_query, kTol, "on the sphere");
}

TEST(CollisionWorldTest, SphereInFrontOfACylinderCap) {
  const CollisionWorld world = OneCylinderAlongX();
  const auto d = world.SignedDistance(Sphere(0.1), At(1.75, 2.1, 3));  // 0.25 m off the +x cap
  ASSERT_TRUE(d);
  EXPECT_NEAR(d->distance_m, 0.15, kTol);
  ExpectPoint({1.5, 2.1, 3}, d->p_W_on_world, kTol, "on the cap");
  ExpectPoint({1.65, 2.1, 3}, d->p_W_on_query, kTol, "on the sphere");
}

TEST(CollisionWorldTest, SphereOffACylinderRim) {
  const CollisionWorld world = OneCylinderAlongX();
  // The rim point (1.5, 2, 3.5); the centre 0.3 m from it, 45 degrees between cap and side.
  const Eigen::Vector3d rim(1.5, 2, 3.5);
  const Eigen::Vector3d n = Eigen::Vector3d(1, 0, 1).normalized();
  const auto d = world.SignedDistance(Sphere(0.1), At(rim + 0.3 * n, Eigen::Matrix3d::Identity()));
  ASSERT_TRUE(d);
  EXPECT_NEAR(d->distance_m, 0.2, kTol);
  ExpectPoint(rim, d->p_W_on_world, kTol, "on the rim");
  ExpectPoint(rim + 0.2 * n, d->p_W_on_query, kTol, "on the sphere");
}

TEST(CollisionWorldTest, RotatedBoxVertexInFrontOfABoxFace) {
  const CollisionWorld world = OneBox();
  // A 0.2 m cube turned so that its vertex (-1, -1, -1) * 0.1 points along -x: that vertex is
  // 0.1 sqrt(3) m from the cube's centre, which stands 0.3 m in front of the +x face.
  const Eigen::Matrix3d R =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d(-1, -1, -1), Eigen::Vector3d(-1, 0, 0))
          .toRotationMatrix();
  const Eigen::Vector3d p_WQ(0.8, 0.3, 0.2);
  const auto d = world.SignedDistance(Box(0.2, 0.2, 0.2), At(p_WQ, R));
  ASSERT_TRUE(d);
  const double vertex = 0.1 * std::sqrt(3.0);
  EXPECT_NEAR(d->distance_m, 0.3 - vertex, kTol);
  ExpectPoint({0.5, 0.3, 0.2}, d->p_W_on_world, kTol, "on the face");
  ExpectPoint({0.8 - vertex, 0.3, 0.2}, d->p_W_on_query, kTol, "the cube's vertex");
}

TEST(CollisionWorldTest, RotatedBoxEdgeInFrontOfABoxFace) {
  // Box-box with rotation about W's z: a 0.2 m cube turned 45 degrees presents a vertical edge,
  // 0.1 sqrt(2) m from its centre, to the +x face. The edge-face contact is a segment: the
  // witness points share a height along it.
  const CollisionWorld world = OneBox();
  const Eigen::Matrix3d R = Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const auto d = world.SignedDistance(Box(0.2, 0.2, 0.2), At(Eigen::Vector3d(0.8, 0.3, 0.2), R));
  ASSERT_TRUE(d);
  const double edge = 0.1 * std::sqrt(2.0);
  EXPECT_NEAR(d->distance_m, 0.3 - edge, kTol);
  EXPECT_NEAR(d->p_W_on_world.x(), 0.5, kTol);
  EXPECT_NEAR(d->p_W_on_world.y(), 0.3, kTol);
  EXPECT_NEAR(d->p_W_on_query.x(), 0.8 - edge, kTol);
  EXPECT_NEAR(d->p_W_on_query.y(), 0.3, kTol);
  EXPECT_GE(d->p_W_on_query.z(), 0.1 - kTol);
  EXPECT_LE(d->p_W_on_query.z(), 0.3 + kTol);
  EXPECT_NEAR(d->p_W_on_query.z(), d->p_W_on_world.z(), kTol);
}

// Penetration: FCL's plain distance says -1; the signed distance is minus the penetration depth.
TEST(CollisionWorldTest, SphereHalfInsideABoxHasMinusItsPenetrationDepth) {
  const CollisionWorld world = OneBox();
  // The centre 0.05 m inside the +x face: 0.15 m of the sphere is in the box.
  const auto d = world.SignedDistance(Sphere(0.1), At(0.45, 0.2, 0.1));
  ASSERT_TRUE(d);
  EXPECT_NEAR(d->distance_m, -0.15, kPenDepthTol);
  ExpectPoint({0.5, 0.2, 0.1}, d->p_W_on_world, kPenTol, "the box's face");
  ExpectPoint({0.35, 0.2, 0.1}, d->p_W_on_query, kPenTol, "the sphere's deepest point");
}

TEST(CollisionWorldTest, SphereWhollyInsideABoxIsPushedOutThroughTheNearestFace) {
  const CollisionWorld world = OneBox();
  // 0.2 m from the +x face (0.8 from +y, 1.4 from +z): 0.3 m to push it out.
  const auto d = world.SignedDistance(Sphere(0.1), At(0.3, 0.2, 0.1));
  ASSERT_TRUE(d);
  EXPECT_NEAR(d->distance_m, -0.3, kPenDepthTol);
  ExpectPoint({0.5, 0.2, 0.1}, d->p_W_on_world, kPenTol, "the box's face");
  ExpectPoint({0.2, 0.2, 0.1}, d->p_W_on_query, kPenTol, "the sphere's deepest point");
}

TEST(CollisionWorldTest, CylinderLinkInsideABox) {
  const CollisionWorld world = OneBox();
  // An arm-link-sized cylinder along z, its axis 0.05 m inside the +x face: 0.115 m deep. Its
  // side meets the face along a line, so only x and y of the witness points are determined.
  const auto d = world.SignedDistance(Cylinder(0.065, 0.2), At(0.45, 0, 0));
  ASSERT_TRUE(d);
  EXPECT_NEAR(d->distance_m, -0.115, kPenDepthTol);
  EXPECT_NEAR(d->p_W_on_world.x(), 0.5, kPenTol);
  EXPECT_NEAR(d->p_W_on_query.x(), 0.385, kPenTol);
  EXPECT_NEAR(d->p_W_on_world.y(), 0, kPenTol);
  EXPECT_NEAR(d->p_W_on_query.y(), 0, kPenTol);
  EXPECT_LE(std::abs(d->p_W_on_query.z()), 0.1 + kPenTol);
}

TEST(CollisionWorldTest, NearestOfSeveralObjectsNamesIt) {
  CollisionWorld world;
  world.AddShape("far_box", Box(1, 1, 1), At(5, 0, 0));          // 4.5 - 0.1 from the query
  world.AddShape("sphere", Sphere(0.5), At(0, 3, 0));             // 2.5 - 0.1
  world.AddShape("shelf", Box(1, 1, 0.1), At(0, 0, 2));           // lower face at z 1.95: 1.85
  world.AddShape("shelf", Cylinder(0.1, 1), At(0, -1.5, 0));      // its leg: 1.4 - 0.1 = 1.3
  world.AddShape("cylinder", Cylinder(0.2, 0.5), At(-2, 0, 0));   // 1.8 - 0.1
  ASSERT_EQ(world.num_objects(), 4);
  ASSERT_EQ(world.num_shapes(), 5);
  const auto d = world.SignedDistance(Sphere(0.1), Eigen::Isometry3d::Identity());
  ASSERT_TRUE(d);
  EXPECT_NEAR(d->distance_m, 1.3, kTol);
  EXPECT_EQ(d->object_name, "shelf");
  EXPECT_EQ(d->object_index, *world.FindObject("shelf"));
  EXPECT_EQ(d->shape_index, 3);
  EXPECT_EQ(world.shape(3).object_index, d->object_index);
  ExpectPoint({0, -1.4, 0}, d->p_W_on_world, kTol, "on the leg");
  ExpectPoint({0, -0.1, 0}, d->p_W_on_query, kTol, "on the sphere");
  EXPECT_FALSE(world.FindObject("table"));
}

TEST(CollisionWorldTest, OfTwoPenetratedObjectsTheDeeperIsReported) {
  // FCL's broad-phase manager stops at the first penetrating pair; this world reports the
  // deepest, whatever the order the shapes were added in.
  for (bool deep_first : {false, true}) {
    CollisionWorld world;
    const auto add_shallow = [&] { world.AddShape("shallow", Box(1, 1, 1), At(0.55, 0, 0)); };
    const auto add_deep = [&] { world.AddShape("deep", Box(1, 1, 1), At(-0.45, 0, 0)); };
    if (deep_first) {
      add_deep();
      add_shallow();
    } else {
      add_shallow();
      add_deep();
    }
    // "shallow" spans x in [0.05, 1.05]: the sphere reaches 0.05 m into it. "deep" spans
    // [-0.95, 0.05]: the centre is inside it, 0.05 m from its +x face, so 0.15 m deep.
    const auto d = world.SignedDistance(Sphere(0.1), At(0, 0, 0));
    ASSERT_TRUE(d);
    EXPECT_EQ(d->object_name, "deep") << "deep first: " << deep_first;
    EXPECT_NEAR(d->distance_m, -0.15, kPenDepthTol);
  }
}

TEST(CollisionWorldTest, CollidesWithinTheMargin) {
  const CollisionWorld world = OneBox();
  const Eigen::Isometry3d X_WQ = At(0.8, 0.2, 0.1);  // 0.2 m from the box
  EXPECT_FALSE(world.Collides(Sphere(0.1), X_WQ, 0));
  EXPECT_FALSE(world.Collides(Sphere(0.1), X_WQ, 0.19));
  EXPECT_TRUE(world.Collides(Sphere(0.1), X_WQ, 0.21));
  EXPECT_TRUE(world.Collides(Sphere(0.1), At(0.45, 0.2, 0.1), 0));  // penetrating
  EXPECT_TRUE(world.Collides(Cylinder(0.065, 0.2), At(0.45, 0, 0), 0));
  EXPECT_FALSE(world.Collides(Cylinder(0.065, 0.2), At(0.6, 0, 0), 0.03));  // 0.035 m clear
  EXPECT_TRUE(world.Collides(Cylinder(0.065, 0.2), At(0.6, 0, 0), 0.04));
  EXPECT_THROW(world.Collides(Sphere(0.1), X_WQ, -0.01), std::invalid_argument);
}

TEST(CollisionWorldTest, CollidesAgreesWithSignedDistance) {
  CollisionWorld world;
  world.AddShape("a", Box(0.4, 0.5, 0.6), At(1, 0, 0.5));
  world.AddShape("b", Cylinder(0.1, 0.8),
                 At(Eigen::Vector3d(0, 1, 0.5),
                    Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitX()).toRotationMatrix()));
  const CollisionShape link = Cylinder(0.065, 0.2);
  for (int i = 0; i < 40; ++i) {
    const double t = i / 40.0;
    const Eigen::Isometry3d X_WQ =
        At(Eigen::Vector3d(1.2 * std::cos(3 * t), 1.2 * std::sin(3 * t), 0.2 + 0.5 * t),
           Eigen::AngleAxisd(5 * t, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix());
    const double distance = world.SignedDistance(link, X_WQ)->distance_m;
    for (double margin : {0.0, 0.05, 0.2}) {
      if (std::abs(distance - margin) < 1e-5) continue;  // too close to call
      EXPECT_EQ(world.Collides(link, X_WQ, margin), distance <= margin)
          << "pose " << i << ", distance " << distance << ", margin " << margin;
    }
  }
}

TEST(CollisionWorldTest, AnEmptyWorldHasNothingNear) {
  const CollisionWorld world;
  EXPECT_FALSE(world.SignedDistance(Sphere(0.1), Eigen::Isometry3d::Identity()));
  EXPECT_FALSE(world.Collides(Sphere(0.1), Eigen::Isometry3d::Identity(), 1.0));
}

TEST(CollisionWorldTest, TheQueryShapesOwnOffsetIsNotApplied) {
  const CollisionWorld world = OneBox();
  CollisionShape offset = Sphere(0.1);
  offset.X_LS = At(5, 5, 5);
  const auto d = world.SignedDistance(offset, At(0.8, 0.2, 0.1));
  ASSERT_TRUE(d);
  EXPECT_NEAR(d->distance_m, 0.2, kTol);
}

TEST(CollisionWorldTest, RejectsBadShapesAndNames) {
  CollisionWorld world;
  EXPECT_THROW(world.AddShape("", Sphere(0.1), Eigen::Isometry3d::Identity()), std::invalid_argument);
  EXPECT_THROW(world.AddShape("zero", Sphere(0), Eigen::Isometry3d::Identity()), std::invalid_argument);
  EXPECT_THROW(world.AddShape("flat", Box(1, 0, 1), Eigen::Isometry3d::Identity()), std::invalid_argument);
  EXPECT_THROW(world.AddShape("nan", Cylinder(0.1, NAN), Eigen::Isometry3d::Identity()),
               std::invalid_argument);
  EXPECT_THROW(world.AddShape("far", Sphere(0.1), At(INFINITY, 0, 0)), std::invalid_argument);
  EXPECT_EQ(world.num_shapes(), 0);
  EXPECT_EQ(world.num_objects(), 0);
  world.AddShape("ok", Sphere(0.1), Eigen::Isometry3d::Identity());
  EXPECT_THROW(world.SignedDistance(Sphere(-1), Eigen::Isometry3d::Identity()), std::invalid_argument);
}

// --- The arm's shapes ---------------------------------------------------------------------------

const std::string kLwrPath = std::string(AJAR_SOURCE_DIR) + "/worlds/robots/lwr4.urdf";

KinematicChain Lwr() { return KinematicChain::FromUrdfFile(kLwrPath, "lwr_base", "lwr_ee"); }

VectorJ SomePosture() {
  VectorJ q(7);
  q << 0.3, 0.8, -0.4, 1.1, 0.5, -0.6, 0.2;
  return q;
}

TEST(ArmCollisionShapesTest, PlacesEveryLinkShapeAtItsLinkPose) {
  const KinematicChain chain = Lwr();
  KinematicsData data(chain);
  const Eigen::Isometry3d X_WB = At(Eigen::Vector3d(0.1, -0.2, 0.3),
                                    Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix());
  ForwardKinematics(chain, X_WB, SomePosture(), &data);
  const std::vector<LinkShape> shapes = ArmCollisionShapes(chain, data);
  size_t expected = 0;
  for (const auto& link : chain.links()) expected += link.collisions.size();
  ASSERT_EQ(shapes.size(), expected);
  ASSERT_GE(shapes.size(), 8u);  // the LWR: a shape on the base and on every link
  size_t k = 0;
  for (int i = 0; i <= chain.num_joints(); ++i) {
    for (const auto& collision : chain.links()[static_cast<size_t>(i)].collisions) {
      EXPECT_EQ(shapes[k].link_index, i);
      EXPECT_EQ(shapes[k].shape.kind, collision.kind);
      EXPECT_TRUE(shapes[k].X_WS.isApprox(data.X_WL[static_cast<size_t>(i)] * collision.X_LS, 1e-12));
      ++k;
    }
  }
  // The base's cylinder stands on the base frame: its centre 0.055 m up the base's z axis.
  EXPECT_EQ(shapes[0].link_index, 0);
  EXPECT_LT((shapes[0].X_WS.translation() - X_WB * Eigen::Vector3d(0, 0, 0.055)).norm(), 1e-12);
}

// Each placed link shape against a small sphere, checked with the closed form of the distance
// from a point to a cylinder or sphere in the shape's own frame: the poses and FCL agree.
TEST(ArmCollisionShapesTest, LinkDistancesMatchTheClosedFormInTheShapeFrame) {
  const KinematicChain chain = Lwr();
  KinematicsData data(chain);
  ForwardKinematics(chain, Eigen::Isometry3d::Identity(), SomePosture(), &data);
  const std::vector<LinkShape> shapes = ArmCollisionShapes(chain, data);
  const double r = 0.01;
  const Eigen::Vector3d p_WP(0.9, -0.4, 1.3);
  CollisionWorld world;
  world.AddShape("probe", Sphere(r), At(p_WP, Eigen::Matrix3d::Identity()));
  for (const LinkShape& s : shapes) {
    const Eigen::Vector3d p_SP = s.X_WS.inverse() * p_WP;
    double expected = 0;
    if (s.shape.kind == CollisionShape::Kind::kSphere) {
      expected = p_SP.norm() - s.shape.radius_m - r;
    } else {
      ASSERT_EQ(s.shape.kind, CollisionShape::Kind::kCylinder);
      const double radial = std::max(p_SP.head<2>().norm() - s.shape.radius_m, 0.0);
      const double axial = std::max(std::abs(p_SP.z()) - s.shape.length_m / 2, 0.0);
      ASSERT_GT(radial + axial, 0) << "the probe is inside link " << s.link_index;
      expected = std::hypot(radial, axial) - r;
    }
    const auto d = world.SignedDistance(s.shape, s.X_WS);
    ASSERT_TRUE(d);
    EXPECT_NEAR(d->distance_m, expected, kTol) << "link " << s.link_index;
    // The witness on the probe is on the segment from its centre towards the link.
    EXPECT_NEAR((d->p_W_on_world - p_WP).norm(), r, kTol) << "link " << s.link_index;
    EXPECT_NEAR((d->p_W_on_query - d->p_W_on_world).norm(), expected, kTol);
  }
}

TEST(ArmCollisionShapesTest, RefillingAllocatesNothing) {
  const KinematicChain chain = Lwr();
  KinematicsData data(chain);
  ForwardKinematics(chain, Eigen::Isometry3d::Identity(), SomePosture(), &data);
  std::vector<LinkShape> shapes;
  ArmCollisionShapes(chain, data, &shapes);
  AllocationCounter counter;
  ArmCollisionShapes(chain, data, &shapes);
  EXPECT_EQ(counter.Stop(), 0);
}

}  // namespace
}  // namespace ajar::geometry
