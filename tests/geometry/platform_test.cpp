// Reading a mobile platform from URDF: what belongs to the platform (worked out by hand), the
// arm's mounting pose, every rejection with a message naming the file, and ur5_mobile.urdf's base.
#include "ajar/geometry/platform.h"

#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <string>

#include "test_text.h"

namespace ajar::geometry {
namespace {

using test_support::Contains;
using test_support::ReplaceFirst;

// world -(fixed)- cart: a 40 kg body (COM 0.2 m up) with a 2 kg lidar fixed 0.3 m forward and
// 0.4 m up, a wheel on a continuous joint (not part of the platform), and a massless mounting plate
// (0.1 m forward, 0.35 m up, turned 90 deg about z) that carries a massless camera and the arm's
// base (0.05 m along the plate's x, 0.02 m up). The arm's base and what hangs off it are the arm's.
constexpr char kCartUrdf[] = R"(<robot name="cart">
  <link name="world"/>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="cart"/><origin xyz="5 5 0"/>
  </joint>
  <link name="cart">
    <inertial><origin xyz="0 0 0.2"/><mass value="40"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="2" iyz="0" izz="3"/></inertial>
    <collision><origin xyz="0 0 0.2"/><geometry><box size="0.6 0.4 0.3"/></geometry></collision>
  </link>
  <joint name="lidar_joint" type="fixed">
    <parent link="cart"/><child link="lidar"/><origin xyz="0.3 0 0.4"/>
  </joint>
  <link name="lidar">
    <inertial><mass value="2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <collision><geometry><cylinder radius="0.05" length="0.1"/></geometry></collision>
  </link>
  <joint name="wheel_joint" type="continuous">
    <parent link="cart"/><child link="wheel"/><origin xyz="0.2 0.2 0.05"/><axis xyz="0 1 0"/>
  </joint>
  <link name="wheel">
    <inertial><mass value="5"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
    <collision><geometry><sphere radius="0.05"/></geometry></collision>
  </link>
  <joint name="plate_joint" type="fixed">
    <parent link="cart"/><child link="plate"/><origin xyz="0.1 0 0.35" rpy="0 0 1.5707963267948966"/>
  </joint>
  <link name="plate">
    <collision><origin xyz="0 0 0.01"/><geometry><box size="0.2 0.3 0.02"/></geometry></collision>
  </link>
  <joint name="camera_joint" type="fixed">
    <parent link="plate"/><child link="camera"/><origin xyz="0 0.1 0"/>
  </joint>
  <link name="camera">
    <collision><geometry><sphere radius="0.03"/></geometry></collision>
  </link>
  <joint name="mount" type="fixed">
    <parent link="plate"/><child link="arm_base"/><origin xyz="0.05 0 0.02"/>
  </joint>
  <link name="arm_base">
    <inertial><mass value="3"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <collision><geometry><cylinder radius="0.07" length="0.1"/></geometry></collision>
  </link>
  <joint name="j1" type="revolute">
    <parent link="arm_base"/><child link="link1"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
  </joint>
  <link name="link1">
    <inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
</robot>)";

const Eigen::Matrix3d kRz90 =
    Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();

TEST(PlatformTest, PlanarPoseIsOnTheFloorTurnedAboutZ) {
  // (1, 2, 90 deg): P's origin at (1, 2, 0), its x axis along W's y, its y axis along W's -x.
  const Eigen::Isometry3d X_WP = PlatformPoseFromPlanar(Eigen::Vector3d(1, 2, M_PI / 2));
  EXPECT_LT((X_WP.translation() - Eigen::Vector3d(1, 2, 0)).norm(), 1e-15);
  EXPECT_LT((X_WP.linear().col(0) - Eigen::Vector3d::UnitY()).norm(), 1e-15);
  EXPECT_LT((X_WP.linear().col(1) + Eigen::Vector3d::UnitX()).norm(), 1e-15);
  EXPECT_LT((X_WP * Eigen::Vector3d(1, 0, 0.5) - Eigen::Vector3d(1, 3, 0.5)).norm(), 1e-15);
}

TEST(PlatformTest, MergesWhatIsFixedToThePlatformButNotTheArm) {
  const PlatformModel platform = ReadPlatformFromString(kCartUrdf, "cart", "arm_base", "cart.urdf");
  EXPECT_EQ(platform.name, "cart");
  // 40 kg at (0, 0, 0.2) and 2 kg at (0.3, 0, 0.4): 42 kg at (0.6, 0, 8.8) / 42. Not the wheel
  // (movable), nor the arm's base; the plate and camera weigh nothing.
  EXPECT_DOUBLE_EQ(platform.inertial.mass_kg, 42);
  EXPECT_LT((platform.inertial.p_LC - Eigen::Vector3d(0.6 / 42, 0, 8.8 / 42)).norm(), 1e-15);
  // Parallel axis of two masses r = (0.3, 0, 0.2) apart, reduced mass 40 * 2 / 42 = 40/21:
  // (40/21) (|r|^2 1 - r r^T) with |r|^2 = 0.13 adds 0.04, 0.13, 0.09 (x 40/21) to the diagonal
  // and -0.06 x 40/21 to xz; the bodies' own inertias add diag(1, 2, 3) + diag(0.01, 0.01, 0.01).
  Eigen::Matrix3d I;
  I << 1.01 + 1.6 / 21, 0, -2.4 / 21,  //
      0, 2.01 + 5.2 / 21, 0,           //
      -2.4 / 21, 0, 3.01 + 3.6 / 21;
  EXPECT_LT((platform.inertial.I_C_L - I).norm(), 1e-14) << platform.inertial.I_C_L;

  // The cart's box, the lidar's cylinder, the plate's box, the camera's sphere, in P.
  ASSERT_EQ(platform.shapes.size(), 4u);
  EXPECT_EQ(platform.shapes[0].kind, CollisionShape::Kind::kBox);
  EXPECT_LT((platform.shapes[0].X_LS.translation() - Eigen::Vector3d(0, 0, 0.2)).norm(), 1e-15);
  EXPECT_EQ(platform.shapes[1].kind, CollisionShape::Kind::kCylinder);
  EXPECT_LT((platform.shapes[1].X_LS.translation() - Eigen::Vector3d(0.3, 0, 0.4)).norm(), 1e-15);
  const CollisionShape& plate = platform.shapes[2];
  EXPECT_EQ(plate.kind, CollisionShape::Kind::kBox);
  EXPECT_TRUE(plate.box_size_m.isApprox(Eigen::Vector3d(0.2, 0.3, 0.02)));
  EXPECT_LT((plate.X_LS.translation() - Eigen::Vector3d(0.1, 0, 0.36)).norm(), 1e-15);
  EXPECT_LT((plate.X_LS.linear() - kRz90).norm(), 1e-15);
  // The camera, 0.1 m along the plate's y, which is -x in P.
  EXPECT_EQ(platform.shapes[3].kind, CollisionShape::Kind::kSphere);
  EXPECT_LT((platform.shapes[3].X_LS.translation() - Eigen::Vector3d(0, 0, 0.35)).norm(), 1e-15);
}

TEST(PlatformTest, ArmBaseSitsAtTheComposedFixedJoints) {
  const PlatformModel platform = ReadPlatformFromString(kCartUrdf, "cart", "arm_base", "cart.urdf");
  // The plate at (0.1, 0, 0.35) turned 90 deg about z; the arm's base 0.05 m along the plate's
  // x (= y in P) and 0.02 m up: (0.1, 0.05, 0.37), turned the same.
  EXPECT_LT((platform.X_PA.translation() - Eigen::Vector3d(0.1, 0.05, 0.37)).norm(), 1e-15);
  EXPECT_LT((platform.X_PA.linear() - kRz90).norm(), 1e-15);
}

void ExpectModelError(const std::string& urdf, const std::string& platform_link,
                      const std::string& arm_base_link, std::initializer_list<std::string> parts) {
  try {
    ReadPlatformFromString(urdf, platform_link, arm_base_link, "broken.urdf");
    ADD_FAILURE() << "no ModelError";
  } catch (const ModelError& e) {
    EXPECT_TRUE(Contains(e.what(), "broken.urdf: "));
    for (const std::string& part : parts) EXPECT_TRUE(Contains(e.what(), part));
  }
}

TEST(PlatformTest, RejectsAMovableJointBetweenPlatformAndArm) {
  const std::string urdf = ReplaceFirst(kCartUrdf, R"(name="plate_joint" type="fixed")",
                                        R"(name="plate_joint" type="continuous")");
  ExpectModelError(
      urdf, "cart", "arm_base",
      {"joint 'plate_joint' between platform link 'cart' and arm base link 'arm_base'", "movable"});
}

TEST(PlatformTest, RejectsMissingOrMisplacedLinks) {
  ExpectModelError(kCartUrdf, "nope", "arm_base", {"platform link 'nope' is not in the model"});
  ExpectModelError(kCartUrdf, "cart", "nope", {"arm base link 'nope' is not in the model"});
  ExpectModelError(kCartUrdf, "cart", "world",
                   {"arm base link 'world' is not below platform link 'cart'"});
  ExpectModelError(kCartUrdf, "lidar", "arm_base",
                   {"arm base link 'arm_base' is not below platform link 'lidar'"});
  ExpectModelError(kCartUrdf, "cart", "cart", {"both 'cart'"});
}

TEST(PlatformTest, RejectsAPlatformWithoutMass) {
  ExpectModelError(kCartUrdf, "plate", "arm_base", {"platform link 'plate'", "no mass"});
}

TEST(PlatformTest, RejectsBadTextAndBadShapes) {
  ExpectModelError("<robot name=\"x\"><link", "cart", "arm_base", {"not a valid URDF"});
  const std::string mesh =
      ReplaceFirst(kCartUrdf, R"(<sphere radius="0.03"/>)", R"(<mesh filename="c.stl"/>)");
  ExpectModelError(mesh, "cart", "arm_base", {"link 'camera'", "collision mesh 'c.stl' not found"});
  const std::string mass = ReplaceFirst(kCartUrdf, R"(<mass value="2"/>)", R"(<mass value="-2"/>)");
  ExpectModelError(mass, "cart", "arm_base",
                   {"link 'lidar'", "mass must be finite and >= 0, got -2"});
}

TEST(PlatformTest, ErrorsFromAFileNameThePath) {
  try {
    ReadPlatform("/nonexistent/robot.urdf", "cart", "arm_base");
    ADD_FAILURE() << "no ModelError";
  } catch (const ModelError& e) {
    EXPECT_TRUE(Contains(e.what(), "/nonexistent/robot.urdf: cannot open file"));
  }
}

// --- ur5_mobile.urdf ----------------------------------------------------------------------------

const std::string kUr5Path = std::string(AJAR_SOURCE_DIR) + "/worlds/robots/ur5_mobile.urdf";

TEST(PlatformUr5Test, TheMobileBaseIsTheStatedBoxWithTheArmOnTop) {
  const PlatformModel platform = ReadPlatform(kUr5Path, "mobile_base", "base_link");
  EXPECT_EQ(platform.name, "mobile_base");
  // 60 kg, a solid 0.60 x 0.50 x 0.36 m box centred 0.2 m up: I = m (b^2 + c^2) / 12 etc.
  EXPECT_DOUBLE_EQ(platform.inertial.mass_kg, 60);
  EXPECT_LT((platform.inertial.p_LC - Eigen::Vector3d(0, 0, 0.2)).norm(), 1e-15);
  const Eigen::Matrix3d I =
      Eigen::Vector3d(5 * (0.25 + 0.1296), 5 * (0.36 + 0.1296), 5 * (0.36 + 0.25)).asDiagonal();
  EXPECT_LT((platform.inertial.I_C_L - I).norm(), 1e-12) << platform.inertial.I_C_L;
  ASSERT_EQ(platform.shapes.size(), 1u);
  EXPECT_EQ(platform.shapes[0].kind, CollisionShape::Kind::kBox);
  EXPECT_TRUE(platform.shapes[0].box_size_m.isApprox(Eigen::Vector3d(0.6, 0.5, 0.36)));
  EXPECT_LT((platform.shapes[0].X_LS.translation() - Eigen::Vector3d(0, 0, 0.2)).norm(), 1e-15);
  // The arm stands on the top face, 0.15 m forward of centre.
  EXPECT_LT((platform.X_PA.translation() - Eigen::Vector3d(0.15, 0, 0.38)).norm(), 1e-15);
  EXPECT_TRUE(platform.X_PA.linear().isIdentity(0));
}

TEST(PlatformUr5Test, RejectsAnArmLinkAsTheMountingPoint) {
  try {
    ReadPlatform(kUr5Path, "mobile_base", "wrist_3_link");
    ADD_FAILURE() << "no ModelError";
  } catch (const ModelError& e) {
    EXPECT_TRUE(Contains(e.what(), kUr5Path + ": joint 'wrist_3_joint' between platform link "
                                              "'mobile_base' and arm base link 'wrist_3_link'"));
  }
}

}  // namespace
}  // namespace ajar::geometry
