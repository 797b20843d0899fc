// The robot's model of itself from its description (sim/robot/src/robot_model.cpp), on a tiny
// inline robot: a platform carrying a planar two-link arm whose flange holds a wrist sensor and a
// hand. What fits, and the messages that say what does not.
#include "ajar/robot/robot_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "ajar/controller/config_error.h"

namespace ajar::robot {
namespace {

// A 40 kg platform (a 0.6 x 0.4 x 0.2 m box on the floor) with the arm's base 0.2 m forward and
// 0.3 m up. Two unit links about z, each limited to +-90 deg; the flange at the tip of link 2
// carries the sensor frame `ft`, and 0.1 m beyond it a 0.5 kg hand (its COM 0.05 m further out),
// and the end-effector `tip` 0.1 m beyond the hand's frame.
constexpr char kMountedArmUrdf[] = R"(<robot name="mounted">
  <link name="platform">
    <inertial><origin xyz="0 0 0.1"/><mass value="40"/>
      <inertia ixx="0.7" ixy="0" ixz="0" iyy="1.3" iyz="0" izz="1.7"/></inertial>
    <collision><origin xyz="0 0 0.1"/><geometry><box size="0.6 0.4 0.2"/></geometry></collision>
  </link>
  <joint name="mount" type="fixed">
    <parent link="platform"/><child link="base"/><origin xyz="0.2 0 0.3"/>
  </joint>
  <link name="base"/>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="l1"/><origin xyz="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="10" velocity="1"/>
  </joint>
  <link name="l1">
    <inertial><origin xyz="0.5 0 0"/><mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.1"/></inertial>
  </link>
  <joint name="j2" type="revolute">
    <parent link="l1"/><child link="l2"/><origin xyz="1 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="10" velocity="1"/>
  </joint>
  <link name="l2">
    <inertial><origin xyz="0.5 0 0"/><mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.1"/></inertial>
  </link>
  <joint name="flange" type="fixed"><parent link="l2"/><child link="ft"/><origin xyz="1 0 0"/></joint>
  <link name="ft"/>
  <joint name="hand_mount" type="fixed">
    <parent link="ft"/><child link="hand"/><origin xyz="0.1 0 0"/>
  </joint>
  <link name="hand">
    <inertial><origin xyz="0.05 0 0"/><mass value="0.5"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.003"/></inertial>
  </link>
  <joint name="ee" type="fixed"><parent link="hand"/><child link="tip"/><origin xyz="0.1 0 0"/></joint>
  <link name="tip"/>
</robot>)";

// The URDF as a file of its own for this test (the loaders read files; each test case runs in a
// process of its own, so each writes its own).
std::string WriteUrdf() {
  const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("ajar_robot_model_" + name + ".urdf");
  std::ofstream(path) << kMountedArmUrdf;
  return path.string();
}

geometry::KinematicChain Chain() {
  return geometry::KinematicChain::FromUrdfString(kMountedArmUrdf, "base", "tip", "mounted.urdf");
}

RobotSpec Robot(const std::string& urdf_path) {
  RobotSpec robot;
  robot.urdf_path = urdf_path;
  robot.base_link = "base";
  robot.ee_link = "tip";
  robot.seed_posture_rad = {0.25, -0.5};
  return robot;
}

double Deg(double deg) { return deg * M_PI / 180.0; }

TEST(ValidateRobotForChainTest, ASeedPostureAndAHomeOfOneAngleAJointFit) {
  const geometry::KinematicChain chain = Chain();
  RobotSpec robot = Robot("mounted.urdf");
  EXPECT_EQ(ValidateRobotForChain(robot, chain), std::nullopt);  // no home: only the seed counts
  robot.home_rad = std::vector<double>{Deg(84), Deg(-84)};      // 6 deg inside the limits
  EXPECT_EQ(ValidateRobotForChain(robot, chain), std::nullopt);
}

// The problem names RobotSpec's field, what came and what was expected, and says it in a sentence.
TEST(ValidateRobotForChainTest, NamesTheFieldAndSaysHowManyAnglesCame) {
  const geometry::KinematicChain chain = Chain();
  RobotSpec robot = Robot("mounted.urdf");
  robot.seed_posture_rad = {0, 0, 0};
  EXPECT_EQ(ValidateRobotForChain(robot, chain),
            (ConfigProblem{"seed_posture_rad", "3 angles", "2 angles for mounted.urdf",
                           "expected 2 angles for mounted.urdf, got 3"}));
  robot = Robot("mounted.urdf");
  robot.home_rad = std::vector<double>{0};
  EXPECT_EQ(ValidateRobotForChain(robot, chain),
            (ConfigProblem{"home_rad", "1 angles", "2 angles for mounted.urdf",
                           "expected 2 angles for mounted.urdf, got 1"}));
}

// The approach plans inside the limits by kStartGraspLimitMargin_rad (5 deg): a home 4 deg from a
// limit is inside the limit but not inside the planning space, on either side.
TEST(ValidateRobotForChainTest, AHomeWithinTheMarginOfALimitNamesTheJointItsAngleAndTheLimits) {
  const geometry::KinematicChain chain = Chain();
  RobotSpec robot = Robot("mounted.urdf");
  const std::string inside =
      "inside its limits [-90.000000, 90.000000] deg by the planner's margin of 5.000000 deg";
  robot.home_rad = std::vector<double>{0, Deg(86)};
  EXPECT_EQ(ValidateRobotForChain(robot, chain),
            (ConfigProblem{"home_rad[1]", "86.000000 deg", inside,
                           "joint 2 ('j2') at 86.000000 deg is not " + inside}));
  robot.home_rad = std::vector<double>{Deg(-86), Deg(100)};  // the first joint found is named
  EXPECT_EQ(ValidateRobotForChain(robot, chain),
            (ConfigProblem{"home_rad[0]", "-86.000000 deg", inside,
                           "joint 1 ('j1') at -86.000000 deg is not " + inside}));
}

TEST(LoadRobotChainTest, ReadsTheChainFromBaseToTip) {
  const geometry::KinematicChain chain = LoadRobotChain(Robot(WriteUrdf()));
  ASSERT_EQ(chain.num_joints(), 2);
  EXPECT_EQ(chain.joints()[0].name, "j1");
  EXPECT_EQ(chain.joints()[1].name, "j2");
  EXPECT_DOUBLE_EQ(chain.joints()[1].upper, M_PI / 2);
  // The fixed joints beyond j2 end in the tip: flange 1 m, hand 0.1 m, tip 0.1 m along l2's x.
  EXPECT_LT((chain.X_LE().translation() - Eigen::Vector3d(1.2, 0, 0)).norm(), 1e-15);
}

// The world file writes angles in degrees: the error names the file's field (`_deg`), in its
// message and in its parts.
TEST(LoadRobotChainTest, AMismatchIsAConfigErrorNamingTheWorldFilesField) {
  const std::string urdf = WriteUrdf();
  RobotSpec robot = Robot(urdf);
  robot.seed_posture_rad = {0};
  try {
    LoadRobotChain(robot);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "field 'robot.seed_posture_deg': expected 2 angles for " + urdf + ", got 1");
    EXPECT_EQ(e.field(), "robot.seed_posture_deg");
    EXPECT_EQ(e.value(), "1 angles");
    EXPECT_EQ(e.expected(), "2 angles for " + urdf);
  }
  robot = Robot(urdf);
  robot.home_rad = std::vector<double>{0, Deg(-88)};
  try {
    LoadRobotChain(robot);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "field 'robot.home_deg[1]': joint 2 ('j2') at -88.000000 deg is not inside its "
              "limits [-90.000000, 90.000000] deg by the planner's margin of 5.000000 deg");
    EXPECT_EQ(e.field(), "robot.home_deg[1]");
    EXPECT_EQ(e.value(), "-88.000000 deg");
  }
}

TEST(LoadRobotChainTest, AnUnusableUrdfIsAModelError) {
  EXPECT_THROW(LoadRobotChain(Robot("/nonexistent/robot.urdf")), geometry::ModelError);
  RobotSpec robot = Robot(WriteUrdf());
  robot.ee_link = "no_such_link";
  EXPECT_THROW(LoadRobotChain(robot), geometry::ModelError);
}

TEST(LoadRobotPlatformTest, ReadsThePlatformAndTheArmsMountOnIt) {
  RobotSpec robot = Robot(WriteUrdf());
  robot.mobile_base = MobileBaseSpec{};
  robot.mobile_base->platform_link = "platform";
  const geometry::PlatformModel platform = LoadRobotPlatform(robot);
  EXPECT_EQ(platform.name, "platform");
  EXPECT_DOUBLE_EQ(platform.inertial.mass_kg, 40);
  EXPECT_LT((platform.inertial.p_LC - Eigen::Vector3d(0, 0, 0.1)).norm(), 1e-15);
  EXPECT_TRUE(platform.X_PA.isApprox(Eigen::Isometry3d(Eigen::Translation3d(0.2, 0, 0.3)), 1e-15));
  ASSERT_EQ(platform.shapes.size(), 1u);
  EXPECT_EQ(platform.shapes[0].box_size_m, Eigen::Vector3d(0.6, 0.4, 0.2));
}

TEST(LoadRobotPlatformTest, ARobotWithoutAMobileBaseOrWithAWrongPlatformLinkIsAnError) {
  RobotSpec robot = Robot(WriteUrdf());
  try {
    LoadRobotPlatform(robot);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "field 'robot': the robot has no mobile base");
  }
  robot.mobile_base = MobileBaseSpec{};
  robot.mobile_base->platform_link = "no_such_link";
  EXPECT_THROW(LoadRobotPlatform(robot), geometry::ModelError);
}

// The sensor reads what holds the hand: the hand's 0.5 kg, its COM 0.1 + 0.05 m out along the
// sensor's x; the sensor frame sits on link 2 (the chain's last link, index 2) at the flange.
TEST(LoadWristSensorTest, TheSensorOnTheLastLinkCarriesTheHand) {
  const geometry::KinematicChain chain = Chain();
  RobotSpec robot = Robot("mounted.urdf");
  robot.ft_sensor_link = "ft";
  const geometry::Payload sensor = LoadWristSensor(robot, chain);
  EXPECT_EQ(sensor.link_index, 2);
  EXPECT_TRUE(sensor.X_LS.isApprox(Eigen::Isometry3d(Eigen::Translation3d(1, 0, 0)), 1e-15));
  EXPECT_DOUBLE_EQ(sensor.inertial_S.mass_kg, 0.5);
  EXPECT_LT((sensor.inertial_S.p_LC - Eigen::Vector3d(0.15, 0, 0)).norm(), 1e-15);
  EXPECT_LT((sensor.inertial_S.I_C_L - Eigen::Vector3d(0.001, 0.002, 0.003).asDiagonal().toDenseMatrix())
                .norm(),
            1e-15);
}

// A link with a movable joint beyond it (l1, the base) holds no rigid payload; a link not in the
// chain (the platform is below the base) is not part of it; both are named with the URDF.
TEST(LoadWristSensorTest, ASensorLinkNotRigidlyOnTheLastLinkIsAConfigErrorNamingIt) {
  const geometry::KinematicChain chain = Chain();
  for (const std::string link : {"l1", "base", "platform", "no_such_link"}) {
    RobotSpec robot = Robot("mounted.urdf");
    robot.ft_sensor_link = link;
    try {
      LoadWristSensor(robot, chain);
      ADD_FAILURE() << link << ": expected a ConfigError";
    } catch (const ConfigError& e) {
      EXPECT_EQ(std::string(e.what()), "field 'robot': the wrist sensor link '" + link +
                                           "' of mounted.urdf is not rigidly part of the "
                                           "chain's last link");
    }
  }
}

}  // namespace
}  // namespace ajar::robot
