// The grasp an episode starts from (sim/robot/src/start_grasp.cpp), worked out by hand on a planar
// three-link arm whose hand points along its last link: the target's direction for handles ahead,
// to the side and straight above; the seed's turn of joint 1 towards the handle and its clamp; and
// the IK reaching a handle where the hand can hold it, at the angles the arm's geometry gives.
#include "ajar/robot/start_grasp.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "test_text.h"

namespace ajar::robot {
namespace {

using controller::VectorJ;
using test_support::ReplaceFirst;

// Three links of 1, 1 and 0.5 m turning about z (limits +-2 rad), 1 kg each at mid-length. The
// end effector E sits at the tip of link 3, pitched by 90 deg: E's z axis is link 3's x axis, so
// the hand points along the last link, horizontally.
constexpr char kThreeLinkArm[] = R"(<robot name="planar3">
  <link name="base"/>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="l1"/><origin xyz="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="10" velocity="1"/>
  </joint>
  <link name="l1">
    <inertial><origin xyz="0.5 0 0"/><mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.1"/></inertial>
  </link>
  <joint name="j2" type="revolute">
    <parent link="l1"/><child link="l2"/><origin xyz="1 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="10" velocity="1"/>
  </joint>
  <link name="l2">
    <inertial><origin xyz="0.5 0 0"/><mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.1"/></inertial>
  </link>
  <joint name="j3" type="revolute">
    <parent link="l2"/><child link="l3"/><origin xyz="1 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="10" velocity="1"/>
  </joint>
  <link name="l3">
    <inertial><origin xyz="0.25 0 0"/><mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.05"/></inertial>
  </link>
  <joint name="ee" type="fixed">
    <parent link="l3"/><child link="hand"/><origin xyz="0.5 0 0" rpy="0 1.5707963267948966 0"/>
  </joint>
  <link name="hand"/>
</robot>)";

geometry::KinematicChain Arm(const std::string& urdf = kThreeLinkArm) {
  return geometry::KinematicChain::FromUrdfString(urdf, "base", "hand", "planar3.urdf");
}

// The arm's base 1 m up at (0.5, -0.2), turned by `yaw_rad` about W's z.
RobotSpec Robot(double yaw_rad = 0) {
  RobotSpec robot;
  robot.X_WB = Eigen::Translation3d(0.5, -0.2, 1.0) * Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ());
  robot.seed_posture_rad = {0.3, 1.5, -0.5};
  return robot;
}

VectorJ Q(double q1, double q2, double q3) { return (VectorJ(3) << q1, q2, q3).finished(); }

// The hand point and its pointing direction by hand: p_BE = (c1 + c12 + 0.5 c123, s1 + s12 +
// 0.5 s123, 0), along (c123, s123, 0).
Eigen::Vector3d HandPoint_B(const VectorJ& q) {
  const double a1 = q[0], a12 = q[0] + q[1], a123 = q[0] + q[1] + q[2];
  return Eigen::Vector3d(std::cos(a1) + std::cos(a12) + 0.5 * std::cos(a123),
                         std::sin(a1) + std::sin(a12) + 0.5 * std::sin(a123), 0);
}

TEST(StartGraspTargetTest, TheHandPointsHorizontallyFromTheBaseToTheHandle) {
  const RobotSpec robot = Robot();
  // Ahead of the base (along W's x), higher up: the height does not tilt the direction.
  geometry::IkTarget target = StartGraspTarget(robot, Eigen::Vector3d(2.5, -0.2, 1.7));
  EXPECT_EQ(target.p_WE, Eigen::Vector3d(2.5, -0.2, 1.7));
  ASSERT_TRUE(target.direction_W);
  EXPECT_LT((*target.direction_W - Eigen::Vector3d(1, 0, 0)).norm(), 1e-15);
  EXPECT_EQ(target.axis_E, Eigen::Vector3d::UnitZ());
  // To the side (W's -y), lower down.
  target = StartGraspTarget(robot, Eigen::Vector3d(0.5, -1.2, 0.4));
  ASSERT_TRUE(target.direction_W);
  EXPECT_LT((*target.direction_W - Eigen::Vector3d(0, -1, 0)).norm(), 1e-15);
  // Diagonal: 3 m along x and 4 m along y from the base, (0.6, 0.8, 0).
  target = StartGraspTarget(robot, Eigen::Vector3d(3.5, 3.8, 0));
  ASSERT_TRUE(target.direction_W);
  EXPECT_LT((*target.direction_W - Eigen::Vector3d(0.6, 0.8, 0)).norm(), 1e-15);
}

// The direction is in W and from the base's position: turning the base does not turn it.
TEST(StartGraspTargetTest, TheBasesYawDoesNotTurnTheDirection) {
  const geometry::IkTarget target = StartGraspTarget(Robot(2.0), Eigen::Vector3d(2.5, -0.2, 1.7));
  ASSERT_TRUE(target.direction_W);
  EXPECT_LT((*target.direction_W - Eigen::Vector3d(1, 0, 0)).norm(), 1e-15);
}

TEST(StartGraspTargetTest, AHandleStraightAboveOrBelowTheBaseLeavesTheDirectionFree) {
  EXPECT_FALSE(StartGraspTarget(Robot(), Eigen::Vector3d(0.5, -0.2, 2.5)).direction_W);
  EXPECT_FALSE(StartGraspTarget(Robot(), Eigen::Vector3d(0.5, -0.2, 0.0)).direction_W);
  // Half a micrometre off the axis is still "above" (the threshold is 1 um); 2 um is not.
  EXPECT_FALSE(StartGraspTarget(Robot(), Eigen::Vector3d(0.5 + 0.5e-6, -0.2, 2.5)).direction_W);
  EXPECT_TRUE(StartGraspTarget(Robot(), Eigen::Vector3d(0.5 + 2e-6, -0.2, 2.5)).direction_W);
}

// Joint 1 turns about the base's z: the seed turns it by the handle's azimuth in B (the base is
// turned by 0.5 rad in W, so a handle at azimuth 0.5 + a in W is at a in B).
TEST(StartGraspSeedTest, TurnsJointOneByTheHandlesAzimuthInTheBaseFrame) {
  const geometry::KinematicChain chain = Arm();
  const RobotSpec robot = Robot(0.5);
  const auto handle_at = [&](double azimuth_B, double distance, double height) {
    return Eigen::Vector3d(robot.X_WB * Eigen::Vector3d(distance * std::cos(azimuth_B),
                                                        distance * std::sin(azimuth_B), height));
  };
  // Ahead in B: the seed posture as it is.
  EXPECT_LT((StartGraspSeed(chain, robot, handle_at(0, 1.5, 0.2)) - Q(0.3, 1.5, -0.5)).norm(), 1e-12);
  // 45 deg to the left, 30 deg to the right (the height does not matter).
  EXPECT_LT((StartGraspSeed(chain, robot, handle_at(M_PI / 4, 2, -0.3)) - Q(0.3 + M_PI / 4, 1.5, -0.5))
                .norm(),
            1e-12);
  EXPECT_LT((StartGraspSeed(chain, robot, handle_at(-M_PI / 6, 1, 0.5)) - Q(0.3 - M_PI / 6, 1.5, -0.5))
                .norm(),
            1e-12);
  // Straight above: no azimuth, no turn.
  EXPECT_EQ(StartGraspSeed(chain, robot, handle_at(0, 0, 1.0)), Q(0.3, 1.5, -0.5));
}

// Behind the base the turn would leave joint 1's limits (+-2 rad): it is clamped to them.
TEST(StartGraspSeedTest, TheTurnIsClampedToJointOnesLimits) {
  const geometry::KinematicChain chain = Arm();
  const RobotSpec robot = Robot();
  const Eigen::Vector3d p_B_left(-1, 1, 0), p_B_right(-1, -1, 0);  // azimuth +-3 pi / 4
  EXPECT_EQ(StartGraspSeed(chain, robot, robot.X_WB * p_B_left), Q(2, 1.5, -0.5));  // 0.3 + 2.36
  EXPECT_EQ(StartGraspSeed(chain, robot, robot.X_WB * p_B_right), Q(-2, 1.5, -0.5));  // 0.3 - 2.36
  // Just inside: 90 deg to the left gives 0.3 + 1.5708 = 1.8708 < 2.
  EXPECT_LT((StartGraspSeed(chain, robot, robot.X_WB * Eigen::Vector3d(0, 1, 0)) -
             Q(0.3 + M_PI / 2, 1.5, -0.5))
                .norm(),
            1e-12);
}

// A first joint that does not turn about the base's z (about x here, or a slide) has no azimuth
// to follow: the seed is the seed posture.
TEST(StartGraspSeedTest, AFirstJointNotAboutTheBasesZIsLeftAlone) {
  const RobotSpec robot = Robot();
  const Eigen::Vector3d p_W = robot.X_WB * Eigen::Vector3d(0, 1.5, 0);  // 90 deg to the left
  const std::string about_x = ReplaceFirst(kThreeLinkArm, R"(<axis xyz="0 0 1"/>)", R"(<axis xyz="1 0 0"/>)");
  EXPECT_EQ(StartGraspSeed(Arm(about_x), robot, p_W), Q(0.3, 1.5, -0.5));
  const std::string slide = ReplaceFirst(kThreeLinkArm, R"(name="j1" type="revolute")",
                                         R"(name="j1" type="prismatic")");
  EXPECT_EQ(StartGraspSeed(Arm(slide), robot, p_W), Q(0.3, 1.5, -0.5));
  // A joint frame pitched by -90 deg turns its x axis onto B's z: that one follows the azimuth.
  const std::string pitched =
      ReplaceFirst(ReplaceFirst(kThreeLinkArm, R"(<axis xyz="0 0 1"/>)", R"(<axis xyz="1 0 0"/>)"),
                   R"(<origin xyz="0 0 0"/>)", R"(<origin xyz="0 0 0" rpy="0 -1.5707963267948966 0"/>)");
  EXPECT_LT((StartGraspSeed(Arm(pitched), robot, p_W) - Q(0.3 + M_PI / 2, 1.5, -0.5)).norm(), 1e-12);
}

TEST(StartGraspSeedTest, ASeedPostureOfTheWrongSizeIsAnError) {
  RobotSpec robot = Robot();
  robot.seed_posture_rad = {0, 0};
  try {
    StartGraspSeed(Arm(), robot, Eigen::Vector3d(1, 0, 0));
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "StartGraspSeed: expected 3 seed angles, got 2");
  }
}

TEST(StartGraspIkOptionsTest, AreTheDocumentedSettings) {
  const geometry::IkOptions ik = StartGraspIkOptions();
  EXPECT_EQ(ik.max_iterations, 500);
  EXPECT_EQ(ik.position_tolerance_m, 1e-5);
  EXPECT_EQ(ik.direction_tolerance_rad, 1e-3);
  EXPECT_EQ(ik.damping, 0.05);
  EXPECT_EQ(ik.posture_gain, 0.1);
  EXPECT_EQ(ik.limit_margin_rad, kStartGraspLimitMargin_rad);
  EXPECT_DOUBLE_EQ(kStartGraspLimitMargin_rad * 180 / M_PI, 5.0);
}

// A handle 1.5 m ahead of the base in B: the hand along B's x puts the wrist (the tip of link 2)
// at (1, 0), so cos q2 = (1 - 1 - 1) / 2 = -1/2. The seed's elbow (q2 > 0) gives q2 = 2 pi / 3,
// q1 = -atan2(sin q2, 1 + cos q2) = -pi / 3, and q3 = 0 - q1 - q2 = -pi / 3. The base is placed
// and turned in W: the answer in joint space is the same.
TEST(SolveStartGraspTest, ReachesAHandleAheadAtTheAnglesWorkedOutByHand) {
  const geometry::KinematicChain chain = Arm();
  const RobotSpec robot = Robot(0.7);
  const Eigen::Vector3d p_WH = robot.X_WB * Eigen::Vector3d(1.5, 0, 0);
  const VectorJ seed = StartGraspSeed(chain, robot, p_WH);
  const auto solution = SolveStartGrasp(chain, robot, p_WH, seed);
  ASSERT_TRUE(solution);
  // Within the IK's tolerances (10 um on levers of about a metre: about 1e-5 rad).
  EXPECT_LT((solution->q - Q(-M_PI / 3, 2 * M_PI / 3, -M_PI / 3)).cwiseAbs().maxCoeff(), 2e-5)
      << solution->q.transpose();
  EXPECT_LE(solution->position_error_m, 1e-5);
  EXPECT_LE(solution->direction_error_rad, 1e-3);
  // By the hand formula: the hand on the handle, pointing from the base to it.
  const double a123 = solution->q.sum();
  EXPECT_LT((robot.X_WB * HandPoint_B(solution->q) - p_WH).norm(), 1e-5);
  EXPECT_LT(std::abs(a123), 1e-3);
}

// Anywhere the hand can point radially at the handle: at (1, 1) in B the hand points along
// (1, 1) / sqrt(2), the wrist 0.5 m back from the handle along it.
TEST(SolveStartGraspTest, ReachesADiagonalHandleWithinItsTolerancesAndTheLimits) {
  const geometry::KinematicChain chain = Arm();
  const RobotSpec robot = Robot();
  const Eigen::Vector3d p_WH = robot.X_WB * Eigen::Vector3d(1, 1, 0);
  const auto solution = SolveStartGrasp(chain, robot, p_WH, StartGraspSeed(chain, robot, p_WH));
  ASSERT_TRUE(solution);
  EXPECT_LT((robot.X_WB * HandPoint_B(solution->q) - p_WH).norm(), 1e-5);
  EXPECT_LT(std::abs(solution->q.sum() - M_PI / 4), 1e-3);
  for (int i = 0; i < 3; ++i) {
    const geometry::ChainJoint& joint = chain.joints()[static_cast<std::size_t>(i)];
    EXPECT_GE(solution->q[i], joint.lower + kStartGraspLimitMargin_rad - 1e-12) << i;
    EXPECT_LE(solution->q[i], joint.upper - kStartGraspLimitMargin_rad + 1e-12) << i;
  }
}

// Out of reach (2.5 m is the arm's full length), or off the arm's plane: no grasp.
TEST(SolveStartGraspTest, AHandleTheHandCannotHoldGivesNothing) {
  const geometry::KinematicChain chain = Arm();
  const RobotSpec robot = Robot();
  for (const Eigen::Vector3d& p_BH : {Eigen::Vector3d(2.6, 0, 0), Eigen::Vector3d(1.5, 0, 0.3)}) {
    const Eigen::Vector3d p_WH = robot.X_WB * p_BH;
    EXPECT_FALSE(SolveStartGrasp(chain, robot, p_WH, StartGraspSeed(chain, robot, p_WH)))
        << p_BH.transpose();
  }
}

}  // namespace
}  // namespace ajar::robot
