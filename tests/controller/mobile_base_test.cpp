#include "ajar/controller/mobile_base.h"

#include <gtest/gtest.h>

#include "config_problem.h"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

#include "ajar/controller/joint_limit_quality.h"
#include "ajar/controller/linear_algebra.h"
#include "allocation_counter.h"
#include "test_util.h"

namespace ajar::controller {
namespace {

using test_support::kValid;
using test_support::Problem;

using test::NearEach;
using test::Vec;

// ---------------------------------------------------------------------------------------------
// A planar 3R arm on the platform, written out by hand (no geometry/): all three joints turn about
// z, the arm's base sits at the offset (0.1, 0.05) in P, links 0.4, 0.35, 0.15 m. The platform's
// planar pose is b = (x, y, yaw) in W. Its hand pose (x, y, yaw) has 3 DoF like the base, so the
// arm can hold the hand still, position and orientation, for any small base motion.
struct PlanarArm {
  static constexpr double kLength[3] = {0.4, 0.35, 0.15};
  static constexpr double kMountX = 0.1, kMountY = 0.05;
  static constexpr double kHeight = 0.8;  // every point at z = 0.8 m: the floor plane is x-y

  // Joint 0, 1, 2 and the hand E in W, and the hand's yaw.
  struct Pose {
    Eigen::Vector3d p[4];
    double yaw_E;
  };

  static Pose Forward(const VectorJ& q, const Eigen::Vector3d& b) {
    Pose pose;
    const double c = std::cos(b.z()), s = std::sin(b.z());
    pose.p[0] = Eigen::Vector3d(b.x() + c * kMountX - s * kMountY,
                                b.y() + s * kMountX + c * kMountY, kHeight);
    double phi = b.z();
    for (int i = 0; i < 3; ++i) {
      phi += q(i);
      pose.p[i + 1] = pose.p[i] + kLength[i] * Eigen::Vector3d(std::cos(phi), std::sin(phi), 0);
    }
    pose.yaw_E = phi;
    return pose;
  }

  // The geometric Jacobian in W of point p for the joints before it: [e_z x (p - p_i); e_z].
  static Jacobian6 Jacobian(const Pose& pose, const Eigen::Vector3d& p, int joints_before) {
    Jacobian6 J = Jacobian6::Zero(6, 3);
    for (int i = 0; i < joints_before; ++i) {
      J.block<3, 1>(0, i) = Eigen::Vector3d::UnitZ().cross(p - pose.p[i]);
      J(5, i) = 1;
    }
    return J;
  }

  // The exact IK: the configuration (elbow sign of q1 > 0) that puts the hand at (p_WE, yaw_E)
  // with the platform at b.
  static VectorJ Inverse(const Eigen::Vector3d& p_WE, double yaw_E, const Eigen::Vector3d& b) {
    const double c = std::cos(b.z()), s = std::sin(b.z());
    const double dx = p_WE.x() - b.x(), dy = p_WE.y() - b.y();
    const double phi3 = yaw_E - b.z();  // hand yaw in P
    // The wrist (joint 2) in the arm's base frame.
    const double wx = c * dx + s * dy - kMountX - kLength[2] * std::cos(phi3);
    const double wy = -s * dx + c * dy - kMountY - kLength[2] * std::sin(phi3);
    const double l0 = kLength[0], l1 = kLength[1];
    const double q1 = std::acos((wx * wx + wy * wy - l0 * l0 - l1 * l1) / (2 * l0 * l1));
    const double q0 = std::atan2(wy, wx) - std::atan2(l1 * std::sin(q1), l0 + l1 * std::cos(q1));
    return Vec({q0, q1, phi3 - q0 - q1});
  }
};

// A configuration well inside the (deliberately off-centre) limits, away from singularities.
const VectorJ kPlanarQ = Vec({0.5, 1.1, -0.7});
const Eigen::Vector3d kPlanarBase(1.0, -0.5, 0.3);
JointLimits PlanarLimits() { return JointLimits{Vec({-2, -0.5, -1.5}), Vec({2, 2.5, 1.0})}; }

// ---------------------------------------------------------------------------------------------
// Eq. (8).

TEST(MobileBaseTest, BaseMotionJacobianByHand) {
  // Lever arm r = p_WE - p_WP = (0.5, -0.4, 1.1): e_z x r = (0.4, 0.5, 0); its z is irrelevant.
  const Eigen::Vector3d p_WE(1.5, 0.8, 1.1), p_WP(1.0, 1.2, 0.0);
  BaseJacobian expected = BaseJacobian::Zero();
  expected(0, 0) = 1;
  expected(1, 1) = 1;
  expected(0, 2) = 0.4;
  expected(1, 2) = 0.5;
  expected(5, 2) = 1;
  EXPECT_TRUE(NearEach(BaseMotionJacobian(p_WE, p_WP), expected, 1e-15));
  // The yaw column is the point's velocity under a small turn of the platform about the vertical
  // through p_WP: (R_z(eps) r - r) / eps -> (0.4, 0.5, 0), error O(eps |r|).
  const double eps = 1e-7;
  const Eigen::Vector3d r = p_WE - p_WP;
  const Eigen::Vector3d turned = Eigen::AngleAxisd(eps, Eigen::Vector3d::UnitZ()) * r;
  EXPECT_TRUE(NearEach((turned - r) / eps, expected.block<3, 1>(0, 2), 1e-7));
}

TEST(MobileBaseTest, CompensationCancelsThePlatformsShare) {
  const BaseJacobian J_bE =
      BaseMotionJacobian(Eigen::Vector3d(1.5, 0.8, 1.1), Eigen::Vector3d(1.0, 1.2, 0.0));
  Twist6 desired;
  desired << 0.1, -0.2, 0.05, 0.01, 0.02, 0.3;
  const Eigen::Vector3d b_dot(0.2, -0.1, 0.5);
  // J_bE b_dot = (0.2 + 0.4 * 0.5, -0.1 + 0.5 * 0.5, 0, 0, 0, 0.5) = (0.4, 0.15, 0, 0, 0, 0.5).
  const Twist6 arm = CompensatedArmTwist(desired, J_bE, b_dot);
  Twist6 expected;
  expected << -0.3, -0.35, 0.05, 0.01, 0.02, -0.2;
  EXPECT_TRUE(NearEach(arm, expected, 1e-15));
  EXPECT_TRUE(NearEach(arm + J_bE * b_dot, desired, 1e-15));
  // Without yaw it is eq. (8) as printed: v_arm - v_base in the floor plane.
  expected << 0.1 - 0.2, -0.2 + 0.1, 0.05, 0.01, 0.02, 0.3;
  EXPECT_TRUE(
      NearEach(CompensatedArmTwist(desired, J_bE, Eigen::Vector3d(0.2, -0.1, 0)), expected, 1e-15));
}

TEST(MobileBaseTest, CompensatedJointVelocityHoldsThePlanarHandStill) {
  // The whole chain of eq. (8) on the planar arm: q_dot = J_arm^# (twist - J_bE b_dot) moves the
  // hand at the desired (planar) twist while the platform moves, to first order in time.
  const PlanarArm::Pose pose = PlanarArm::Forward(kPlanarQ, kPlanarBase);
  const Jacobian6 J_arm = PlanarArm::Jacobian(pose, pose.p[3], 3);
  const BaseJacobian J_bE = BaseMotionJacobian(pose.p[3], Eigen::Vector3d(1.0, -0.5, 0.0));
  const Eigen::Vector3d b_dot(0.2, -0.1, 0.5);
  const Twist6 still = Twist6::Zero();
  const VectorJ q_dot =
      DampedPseudoInverseTimes(J_arm, CompensatedArmTwist(still, J_bE, b_dot), 0.0);
  const double h = 1e-7;
  const PlanarArm::Pose moved = PlanarArm::Forward(kPlanarQ + h * q_dot, kPlanarBase + h * b_dot);
  // Hand displacement O(h^2) = 1e-14 m against O(h) = 1e-7 m without compensation.
  EXPECT_TRUE(NearEach(moved.p[3], pose.p[3], 1e-12));
  EXPECT_NEAR(moved.yaw_E, pose.yaw_E, 1e-14);
}

// ---------------------------------------------------------------------------------------------
// Eq. (9)'s local gradient against the paper's literal finite evaluation F(q + dq).

TEST(MobileBaseTest, QualityGradientMatchesTheLocalEvaluationOfF) {
  const PlanarArm::Pose pose = PlanarArm::Forward(kPlanarQ, kPlanarBase);
  const Jacobian6 J_arm = PlanarArm::Jacobian(pose, pose.p[3], 3);
  const Eigen::Vector3d p_WP(kPlanarBase.x(), kPlanarBase.y(), 0);
  const BaseJacobian J_bE = BaseMotionJacobian(pose.p[3], p_WP);
  const JointLimits limits = PlanarLimits();
  const Eigen::Vector3d gradient = BaseQualityGradient(J_arm, J_bE, kPlanarQ, limits, 0.0);

  // The planar rows (vx, vy, wz) of J_arm are square: the instantaneous IK (1) by its own inverse.
  Eigen::Matrix3d J_planar;
  J_planar << J_arm.row(0), J_arm.row(1), J_arm.row(5);
  Eigen::Matrix3d J_bE_planar;
  J_bE_planar << J_bE.row(0), J_bE.row(1), J_bE.row(5);
  const double F = JointLimitQuality(kPlanarQ, limits);
  // Forward differences err by h/2 times F's curvature along db through the IK (about 1.3 here):
  // measured 1e-9 to 7e-8 at h = 1e-7. The central difference of the instantaneous IK is exact
  // (F is quadratic in q, dq linear in db), so it agrees to rounding, eps |F| / h ~ 1e-11.
  const double h = 1e-7;
  EXPECT_TRUE(NearEach(PlanarArm::Inverse(pose.p[3], pose.yaw_E, kPlanarBase), kPlanarQ, 1e-14));
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d db = h * Eigen::Vector3d::Unit(k);
    // F(q + dq), dq = -J^-1 J_bE db: the hand held still by the instantaneous IK.
    const VectorJ dq = -J_planar.inverse() * J_bE_planar * db;
    EXPECT_NEAR(gradient(k), (JointLimitQuality(kPlanarQ + dq, limits) - F) / h, 1e-7) << k;
    EXPECT_NEAR(
        gradient(k),
        (JointLimitQuality(kPlanarQ + dq, limits) - JointLimitQuality(kPlanarQ - dq, limits)) /
            (2 * h),
        1e-9)
        << k;
    // F at the exact IK solution with the platform displaced and the hand where it was.
    const VectorJ q_moved = PlanarArm::Inverse(pose.p[3], pose.yaw_E, kPlanarBase + db);
    EXPECT_NEAR(gradient(k), (JointLimitQuality(q_moved, limits) - F) / h, 1e-7) << k;
  }
  // Moving the base along the gradient raises F (the term ascends eq. (9)).
  const VectorJ q_up =
      PlanarArm::Inverse(pose.p[3], pose.yaw_E, kPlanarBase + 1e-3 * gradient.normalized());
  EXPECT_GT(JointLimitQuality(q_up, limits), F);
}

// A 7-joint arm-like Jacobian (6 x 7, full row rank) with entries of both signs, no two alike.
Jacobian6 SevenJointJacobian() {
  Jacobian6 J(6, 7);
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < 7; ++c) J(r, c) = std::sin(1.0 + 1.7 * r + 2.3 * c + 0.4 * r * c);
  }
  return J;
}

JointLimits SevenJointLimits() {
  return JointLimits{Vec({-2.9, -2.0, -2.9, -2.0, -2.9, -2.0, -2.9}),
                     Vec({2.9, 2.0, 2.9, 2.0, 2.9, 2.0, 2.9})};
}

TEST(MobileBaseTest, RedundantDampedGradientIsTheTransposeOfTheCompensation) {
  // 7 joints, lambda = 0.05: the hand is held still only approximately, but the gradient is still
  // exactly the derivative of F(q + dq) with dq = -J^# J_bE db (central differences, exact for
  // quadratic F).
  const Jacobian6 J = SevenJointJacobian();
  const BaseJacobian J_bE =
      BaseMotionJacobian(Eigen::Vector3d(0.7, 0.3, 1.0), Eigen::Vector3d(0.1, -0.2, 0));
  const VectorJ q = Vec({0.3, -0.8, 1.1, 1.5, -0.4, 0.9, 0.2});
  const JointLimits limits = SevenJointLimits();
  const double lambda = 0.05;
  const Eigen::Vector3d gradient = BaseQualityGradient(J, J_bE, q, limits, lambda);
  const double h = 1e-6;
  for (int k = 0; k < 3; ++k) {
    const VectorJ dq =
        -DampedPseudoInverseTimes(J, Twist6(J_bE * (h * Eigen::Vector3d::Unit(k))), lambda);
    const double difference =
        (JointLimitQuality(q + dq, limits) - JointLimitQuality(q - dq, limits)) / (2 * h);
    EXPECT_NEAR(gradient(k), difference, 1e-9) << k;
  }
  EXPECT_GT(gradient.norm(), 1e-3);  // not trivially zero
}

// ---------------------------------------------------------------------------------------------
// The critical zone.

TEST(MobileBaseTest, ZoneDistanceGradientMatchesTheDisplacedPlanarArm) {
  // The zone: a vertical cylinder of radius 0.25 m about the platform point (-0.1, 0) in P, moving
  // with the platform. The checked point: the planar arm's elbow (joint 1), moved by joint 0 only.
  const double radius = 0.25;
  const auto centre = [](const Eigen::Vector3d& b) {
    return Eigen::Vector3d(b.x() - 0.1 * std::cos(b.z()), b.y() - 0.1 * std::sin(b.z()),
                           PlanarArm::kHeight);
  };
  const PlanarArm::Pose pose = PlanarArm::Forward(kPlanarQ, kPlanarBase);
  const Eigen::Vector3d offset = pose.p[1] - centre(kPlanarBase);
  ZoneLinkInput link;
  link.distance_m = offset.norm() - radius;
  link.n_W = offset.normalized();
  link.p_link_W = pose.p[1];
  link.p_zone_W = centre(kPlanarBase) + radius * link.n_W;
  link.Jp_link = PlanarArm::Jacobian(pose, pose.p[1], 1).topRows<3>();

  const Jacobian6 J_arm = PlanarArm::Jacobian(pose, pose.p[3], 3);
  const BaseJacobian J_bE =
      BaseMotionJacobian(pose.p[3], Eigen::Vector3d(kPlanarBase.x(), kPlanarBase.y(), 0));
  const Eigen::Vector3d gradient =
      ZoneDistanceGradient(link, CompensatingJointMotion(J_arm, J_bE, 0.0));
  // Displace the platform, hold the hand by the exact IK, measure the elbow's distance to the
  // displaced zone. Forward differences: error O(h) (measured below 1e-7 at h = 1e-7).
  const double h = 1e-7;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d b = kPlanarBase + h * Eigen::Vector3d::Unit(k);
    const VectorJ q = PlanarArm::Inverse(pose.p[3], pose.yaw_E, b);
    const double distance = (PlanarArm::Forward(q, b).p[1] - centre(b)).norm() - radius;
    EXPECT_NEAR(gradient(k), (distance - link.distance_m) / h, 1e-7) << k;
  }
  EXPECT_GT(gradient.head<2>().norm(), 0.05);  // not trivially zero (0.097)
}

TEST(MobileBaseTest, YawRigidMotionCountsOnlyForANormalAcrossTheWitnessPoints) {
  // No arm motion (dq/db = 0): what is left is n . (e_z x (p_link - p_zone)) in the yaw column.
  const BaseToJoint no_arm_motion = BaseToJoint::Zero(3, 3);
  ZoneLinkInput link;
  link.Jp_link = Jacobian3::Zero(3, 3);
  link.p_zone_W = Eigen::Vector3d(0.2, 0.1, 0.3);
  // Witness points along n: a rigid turn keeps their distance, the gradient is zero.
  link.n_W = Eigen::Vector3d(0.6, 0.8, 0);
  link.p_link_W = link.p_zone_W + 0.05 * link.n_W;
  EXPECT_TRUE(NearEach(ZoneDistanceGradient(link, no_arm_motion), Eigen::Vector3d::Zero(), 1e-16));
  // n = e_x across p_link - p_zone = (0, 0.1, 0): e_z x (0, 0.1, 0) = (-0.1, 0, 0), n . = -0.1.
  link.n_W = Eigen::Vector3d::UnitX();
  link.p_link_W = link.p_zone_W + Eigen::Vector3d(0, 0.1, 0);
  EXPECT_TRUE(
      NearEach(ZoneDistanceGradient(link, no_arm_motion), Eigen::Vector3d(0, 0, -0.1), 1e-16));
}

TEST(MobileBaseTest, RepellingVelocityRampsFromTheInfluenceDistance) {
  const ZoneRepulsionParams params{.influence_m = 0.2, .gain_m_per_s = 0.4};
  // x-y gradient (-1.2, -1.6): unit (-0.6, -0.8); its yaw part does not matter.
  const Eigen::Vector3d gradient(-1.2, -1.6, 3.0);
  // d = 0.05: (0.2 - 0.05) / 0.2 = 0.75; 0.4 * 0.75 = 0.3 m/s along (-0.6, -0.8).
  EXPECT_TRUE(
      NearEach(RepellingVelocity(0.05, gradient, params), Eigen::Vector3d(-0.18, -0.24, 0), 1e-16));
  EXPECT_TRUE(
      NearEach(RepellingVelocity(0.1, gradient, params), Eigen::Vector3d(-0.12, -0.16, 0), 1e-16));
  // Full speed at the border and inside, nothing at or beyond the influence distance.
  EXPECT_TRUE(
      NearEach(RepellingVelocity(0.0, gradient, params), Eigen::Vector3d(-0.24, -0.32, 0), 1e-16));
  EXPECT_TRUE(NearEach(RepellingVelocity(-0.03, gradient, params), Eigen::Vector3d(-0.24, -0.32, 0),
                       1e-16));
  EXPECT_TRUE(NearEach(RepellingVelocity(0.2, gradient, params), Eigen::Vector3d::Zero(), 0));
  EXPECT_TRUE(NearEach(RepellingVelocity(0.5, gradient, params), Eigen::Vector3d::Zero(), 0));
  // A link that base translation cannot move has no direction to be repelled along.
  EXPECT_TRUE(NearEach(RepellingVelocity(0.0, Eigen::Vector3d(1e-10, 0, 1), params),
                       Eigen::Vector3d::Zero(), 0));
}

// ---------------------------------------------------------------------------------------------
// The base law on a "gantry" arm whose numbers are easy by hand: joint 0 slides the hand along x,
// joint 1 along y, joint 2 turns it about z; limits [-1, 1]. With the hand 0.5, 0.2 m from the
// platform origin (e_z x r = (-0.2, 0.5, 0)) and lambda = 0 (J^# = J^T on J's row space):
//   dq/db = -[[1, 0, -0.2], [0, 1, 0.5], [0, 0, 1]]
// At q = (0.6, -0.3, 0.12): grad_q F = -q / (3 * 2^2) = (-0.05, 0.025, -0.01), so
//   grad_b F = (dq/db)^T grad_q F = (0.05, -0.025, -(0.01 + 0.0125 - 0.01))
//            = (0.05, -0.025, -0.0125),
//   F = -((0.3)^2 + (0.15)^2 + (0.06)^2) / 6 = -0.1161 / 6 = -0.01935.
// With gain_xy = 2 m^2/s and gain_yaw = 4 rad^2/s: v_q = (0.1, -0.05, -0.05).
// A link whose witness point moves with joints 0 and 1 (Jp = [e_x e_y 0]) has
//   grad_b d = n^T Jp dq/db = -(n_x, n_y, -0.2 n_x + 0.5 n_y).
BaseLawInput GantryInput() {
  BaseLawInput input;
  input.q = Vec({0.6, -0.3, 0.12});
  input.J_arm_WE = Jacobian6::Zero(6, 3);
  input.J_arm_WE(0, 0) = 1;
  input.J_arm_WE(1, 1) = 1;
  input.J_arm_WE(5, 2) = 1;
  input.p_WP = Eigen::Vector3d(2.0, 1.0, 0.0);
  input.p_WE = input.p_WP + Eigen::Vector3d(0.5, 0.2, 0.9);
  return input;
}

BaseLawParams GantryParams() {
  BaseLawParams params;
  params.quality = {.mode = QualityMode::kAlways,
                    .gain_xy_m2_per_s = 2,
                    .gain_yaw_rad2_per_s = 4,
                    .threshold = 0,
                    .band = 0};
  params.zone = {.influence_m = 0.2, .gain_m_per_s = 0};
  // Limits that do not bind with dt = 1 s and a previous command of zero.
  params.limits = {.max_speed_m_per_s = 10,
                   .max_yaw_rate_rad_per_s = 10,
                   .max_accel_m_per_s2 = 100,
                   .max_yaw_accel_rad_per_s2 = 100};
  params.arm_limits = JointLimits{Vec({-1, -1, -1}), Vec({1, 1, 1})};
  params.pinv_damping = 0;
  return params;
}

// Adds a link at distance d whose normal n (unit, z = 0) points from the zone to the link point.
void AddGantryLink(double distance_m, const Eigen::Vector3d& n_W, BaseLawInput* input) {
  ZoneLinkInput& link = input->links[static_cast<std::size_t>(input->num_links++)];
  link.distance_m = distance_m;
  link.n_W = n_W;
  link.p_zone_W = Eigen::Vector3d(2.2, 1.1, 0.3);
  link.p_link_W = link.p_zone_W + distance_m * n_W;
  link.Jp_link = Jacobian3::Zero(3, 3);
  link.Jp_link(0, 0) = 1;
  link.Jp_link(1, 1) = 1;
}

BaseCommand GantryCommand(const BaseLawInput& input, const BaseLawParams& params) {
  return ComputeBaseCommand(input, params, Eigen::Vector3d::Zero(), 1.0);
}

TEST(MobileBaseTest, QualityTermByHand) {
  const BaseCommand command = GantryCommand(GantryInput(), GantryParams());
  EXPECT_NEAR(command.quality, -0.01935, 1e-16);
  EXPECT_TRUE(NearEach(command.quality_gradient, Eigen::Vector3d(0.05, -0.025, -0.0125), 1e-16));
  EXPECT_EQ(command.quality_weight, 1.0);
  EXPECT_TRUE(NearEach(command.b_dot_W, Eigen::Vector3d(0.1, -0.05, -0.05), 1e-16));
  EXPECT_TRUE(NearEach(command.quality_velocity, command.b_dot_W, 0));
  EXPECT_TRUE(NearEach(command.repel_W, Eigen::Vector3d::Zero(), 0));
  EXPECT_EQ(command.active_links, 0);
  EXPECT_EQ(command.min_distance_m, std::numeric_limits<double>::infinity());
  EXPECT_TRUE(command.finite);
  // The same gradient from the free function.
  const BaseLawInput input = GantryInput();
  EXPECT_TRUE(
      NearEach(BaseQualityGradient(input.J_arm_WE, BaseMotionJacobian(input.p_WE, input.p_WP),
                                   input.q, GantryParams().arm_limits, 0.0),
               command.quality_gradient, 0));
}

TEST(MobileBaseTest, QualityWeightOfBothBehaviours) {
  BaseQualityParams params{.mode = QualityMode::kAlways,
                           .gain_xy_m2_per_s = 1,
                           .gain_yaw_rad2_per_s = 1,
                           .threshold = -0.02,
                           .band = 0.04};
  for (const double F : {0.0, -0.03, -0.125}) EXPECT_EQ(QualityWeight(F, params), 1.0) << F;
  params.mode = QualityMode::kNearLimits;
  // w = clamp((-0.02 - F) / 0.04, 0, 1).
  EXPECT_EQ(QualityWeight(0.0, params), 0.0);
  EXPECT_EQ(QualityWeight(-0.02, params), 0.0);
  EXPECT_NEAR(QualityWeight(-0.03, params), 0.25, 1e-15);
  EXPECT_NEAR(QualityWeight(-0.05, params), 0.75, 1e-15);
  EXPECT_NEAR(QualityWeight(-0.06, params), 1.0, 1e-15);
  EXPECT_EQ(QualityWeight(-0.125, params), 1.0);
  EXPECT_EQ(QualityWeight(std::nan(""), params), 0.0);

  // In the law: F = -0.01935, threshold -0.01, band 0.02: w = 0.00935 / 0.02 = 0.4675.
  BaseLawParams law = GantryParams();
  law.quality.mode = QualityMode::kNearLimits;
  law.quality.threshold = -0.01;
  law.quality.band = 0.02;
  const BaseCommand command = GantryCommand(GantryInput(), law);
  EXPECT_NEAR(command.quality_weight, 0.4675, 1e-15);
  EXPECT_TRUE(NearEach(command.b_dot_W, Eigen::Vector3d(0.04675, -0.023375, -0.023375), 1e-16));
  // Mid-range joints: F = 0 is above the threshold, the base stays put.
  BaseLawInput centred = GantryInput();
  centred.q.setZero();
  EXPECT_TRUE(NearEach(GantryCommand(centred, law).b_dot_W, Eigen::Vector3d::Zero(), 0));
}

TEST(MobileBaseTest, OneActiveLinkRepelsAndLimitsTheQualityTerm) {
  BaseLawParams params = GantryParams();
  params.zone.gain_m_per_s = 0.4;
  BaseLawInput input = GantryInput();
  // n = (0.6, 0.8, 0): grad_b d = -(0.6, 0.8, -0.12 + 0.4) = (-0.6, -0.8, -0.28), g = (-0.6, -0.8):
  // the base backs away from the link so that the arm, compensating, draws it out of the zone.
  AddGantryLink(0.05, Eigen::Vector3d(0.6, 0.8, 0), &input);
  const BaseCommand command = GantryCommand(input, params);
  // v_rep = 0.4 * 0.75 * (-0.6, -0.8) = (-0.18, -0.24).
  EXPECT_TRUE(NearEach(command.repel_W, Eigen::Vector3d(-0.18, -0.24, 0), 1e-16));
  // v_q . g = -0.06 + 0.04 = -0.02 < 0: remove it, (0.1, -0.05) + 0.02 (-0.6, -0.8)
  // = (0.088, -0.066). The yaw -0.05 grows d (-0.05 * -0.28 > 0): kept.
  EXPECT_TRUE(NearEach(command.quality_velocity, Eigen::Vector3d(0.088, -0.066, -0.05), 1e-16));
  EXPECT_TRUE(NearEach(command.b_dot_W, Eigen::Vector3d(-0.092, -0.306, -0.05), 1e-16));
  EXPECT_EQ(command.active_links, 1);
  EXPECT_EQ(command.min_distance_m, 0.05);
}

// The arm's command and the base law share one factorisation of J_arm^# a cycle: the command from
// it must be the one the law computes on its own, bit for bit (damped, a link active).
TEST(MobileBaseTest, APseudoInverseFactoredByTheCallerGivesTheSameCommand) {
  BaseLawParams params = GantryParams();
  params.pinv_damping = 0.05;
  params.zone.gain_m_per_s = 0.4;
  BaseLawInput input = GantryInput();
  AddGantryLink(0.05, Eigen::Vector3d(0.6, 0.8, 0), &input);
  const BaseCommand own = GantryCommand(input, params);
  const DampedPseudoInverse6 J_arm_pinv(input.J_arm_WE, params.pinv_damping);
  const BaseCommand shared =
      ComputeBaseCommand(input, J_arm_pinv, params, Eigen::Vector3d::Zero(), 1.0);
  EXPECT_EQ(shared.b_dot_W, own.b_dot_W);
  EXPECT_EQ(shared.quality_gradient, own.quality_gradient);
  EXPECT_EQ(shared.repel_W, own.repel_W);
  EXPECT_NE(own.quality_gradient, Eigen::Vector3d::Zero());
  // And the columns of dq/db are the factor's own products.
  const BaseJacobian J_bE = BaseMotionJacobian(input.p_WE, input.p_WP);
  EXPECT_EQ(CompensatingJointMotion(J_arm_pinv, J_bE),
            CompensatingJointMotion(input.J_arm_WE, J_bE, params.pinv_damping));
}

TEST(MobileBaseTest, PriorityRemovesOnlyWhatPushesIntoTheZone) {
  // Repelling gain 0: only the projection acts. v_q = (0.1, -0.05, -0.05).
  // n = e_x: grad_b d = (-1, 0, 0.2), g = (-1, 0). v_q . g = -0.1: its x part goes; its yaw would
  // shrink d (-0.05 * 0.2 < 0): it goes too.
  BaseLawInput into = GantryInput();
  AddGantryLink(0.1, Eigen::Vector3d::UnitX(), &into);
  EXPECT_TRUE(
      NearEach(GantryCommand(into, GantryParams()).b_dot_W, Eigen::Vector3d(0, -0.05, 0), 1e-16));
  // n = -e_x: grad_b d = (1, 0, -0.2); the quality term grows d in x and in yaw: all kept.
  BaseLawInput away = GantryInput();
  AddGantryLink(0.1, -Eigen::Vector3d::UnitX(), &away);
  EXPECT_TRUE(NearEach(GantryCommand(away, GantryParams()).b_dot_W,
                       Eigen::Vector3d(0.1, -0.05, -0.05), 1e-16));
  // The same link beyond the influence distance is not active: nothing removed.
  BaseLawInput far = GantryInput();
  AddGantryLink(0.3, Eigen::Vector3d::UnitX(), &far);
  const BaseCommand command = GantryCommand(far, GantryParams());
  EXPECT_TRUE(NearEach(command.b_dot_W, Eigen::Vector3d(0.1, -0.05, -0.05), 1e-16));
  EXPECT_EQ(command.active_links, 0);
  EXPECT_EQ(command.min_distance_m, 0.3);
}

TEST(MobileBaseTest, ObstacleDistanceGradientByHand) {
  // n = -e_y (the obstacle on the platform's +y side), witness 0.3, 0.25 ahead and left of P:
  // e_z x (0.3, 0.25, 0.2) = (-0.25, 0.3, 0), so a yaw turns the witness by n . that = -0.3.
  ObstacleInput obstacle;
  obstacle.n_W = -Eigen::Vector3d::UnitY();
  const Eigen::Vector3d p_WP(2.0, 1.0, 0.0);
  obstacle.p_platform_W = p_WP + Eigen::Vector3d(0.3, 0.25, 0.2);
  EXPECT_TRUE(NearEach(ObstacleDistanceGradient(obstacle, p_WP), Eigen::Vector3d(0, -1, -0.3),
                       1e-15));  // 2.25 - 2 is not exact in binary
}

// An obstacle 5 cm in front of the platform (n = -e_x, witness on the front face straight ahead:
// grad_b d = (-1, 0, 0)), field influence 0.2 m, gain 0.3 m/s: v_obs = 0.3 * 0.75 * (-1, 0) =
// (-0.225, 0). A zone link whose field pushes the base forward (n = -e_x: grad_b d = (1, 0, -0.2),
// zone gain 0.4: v_rep = 0.4 * 0.75 * (1, 0) = (0.3, 0)), into the obstacle: removed. The quality
// term (0.1, -0.05, -0.05) loses its x part to the obstacle; its yaw does not turn the witness.
TEST(MobileBaseTest, TheObstacleFieldRepelsAndOverridesZoneAndQuality) {
  BaseLawParams params = GantryParams();
  params.zone.gain_m_per_s = 0.4;
  params.obstacles = {.enabled = true, .influence_m = 0.2, .gain_m_per_s = 0.3};
  BaseLawInput input = GantryInput();
  AddGantryLink(0.05, -Eigen::Vector3d::UnitX(), &input);
  ObstacleInput& obstacle = input.obstacles[0];
  obstacle.distance_m = 0.05;
  obstacle.n_W = -Eigen::Vector3d::UnitX();
  obstacle.p_platform_W = input.p_WP + Eigen::Vector3d(0.3, 0, 0.2);
  input.num_obstacles = 1;
  const BaseCommand command = GantryCommand(input, params);
  EXPECT_TRUE(NearEach(command.obstacle_repel_W, Eigen::Vector3d(-0.225, 0, 0), 1e-16));
  EXPECT_TRUE(NearEach(command.repel_W, Eigen::Vector3d::Zero(), 1e-16));
  EXPECT_TRUE(NearEach(command.quality_velocity, Eigen::Vector3d(0, -0.05, -0.05), 1e-16));
  EXPECT_TRUE(NearEach(command.b_dot_W, Eigen::Vector3d(-0.225, -0.05, -0.05), 1e-16));
  EXPECT_EQ(command.active_obstacles, 1);
  EXPECT_EQ(command.min_obstacle_distance_m, 0.05);
  EXPECT_EQ(command.active_links, 1);

  // Beyond the influence: nothing repelled or removed by it; the zone's field pushes again.
  obstacle.distance_m = 0.25;
  const BaseCommand far = GantryCommand(input, params);
  EXPECT_EQ(far.active_obstacles, 0);
  EXPECT_EQ(far.min_obstacle_distance_m, 0.25);
  EXPECT_TRUE(NearEach(far.repel_W, Eigen::Vector3d(0.3, 0, 0), 1e-16));

  // The field off (the paper's open room): the obstacles are not even looked at.
  obstacle.distance_m = 0.05;
  params.obstacles.enabled = false;
  const BaseCommand off = GantryCommand(input, params);
  EXPECT_EQ(off.active_obstacles, 0);
  EXPECT_EQ(off.min_obstacle_distance_m, std::numeric_limits<double>::infinity());
  EXPECT_TRUE(NearEach(off.b_dot_W, Eigen::Vector3d(0.3 + 0.1, -0.05, -0.05), 1e-16));
}

TEST(MobileBaseTest, ObstacleFieldParametersAreCheckedWhenOn) {
  using P = ObstacleRepulsionParams;
  EXPECT_EQ((P{.enabled = false, .influence_m = 0, .gain_m_per_s = 0}).Validate(), kValid);
  EXPECT_EQ((P{.enabled = true, .influence_m = 0.1, .gain_m_per_s = 0}).Validate(), kValid);
  EXPECT_EQ((P{.enabled = true, .influence_m = 0, .gain_m_per_s = 0.3}).Validate(),
            Problem("influence_m", "0", "a finite value > 0"));
  BaseLawParams params = GantryParams();
  params.zone.gain_m_per_s = 0.1;
  params.obstacles = {.enabled = true, .influence_m = 0.2, .gain_m_per_s = -1};
  EXPECT_EQ(params.Validate(), Problem("obstacles.gain_m_per_s", "-1", "a finite value >= 0"));
}

TEST(MobileBaseTest, TwoActiveLinksShareTheProjection) {
  // g1 = (-1, 0) (n = e_x) and g2 = (0, 1) (n = -e_y): (0.1, -0.05) loses x, then y.
  BaseLawInput corner = GantryInput();
  AddGantryLink(0.1, Eigen::Vector3d::UnitX(), &corner);
  AddGantryLink(0.15, -Eigen::Vector3d::UnitY(), &corner);
  BaseCommand command = GantryCommand(corner, GantryParams());
  EXPECT_TRUE(NearEach(command.quality_velocity, Eigen::Vector3d::Zero(), 1e-16));
  EXPECT_EQ(command.active_links, 2);
  EXPECT_EQ(command.min_distance_m, 0.1);
  // g1 = (-1, 0), g2 = (0.6, 0.8) (n = (-0.6, -0.8, 0)): after g1, (0, -0.05); after g2,
  // (0, -0.05) + 0.04 (0.6, 0.8) = (0.024, -0.018), which pushes along -g1 again. The cone
  // {v . g1 >= 0, v . g2 >= 0} holds no point nearer v_q than 0, so the x-y quality part goes.
  BaseLawInput wedge = GantryInput();
  AddGantryLink(0.1, Eigen::Vector3d::UnitX(), &wedge);
  AddGantryLink(0.1, Eigen::Vector3d(-0.6, -0.8, 0), &wedge);
  command = GantryCommand(wedge, GantryParams());
  EXPECT_TRUE(NearEach(command.quality_velocity, Eigen::Vector3d::Zero(), 0));
}

TEST(MobileBaseTest, SpeedAndAccelerationLimitsByHand) {
  const BaseMotionLimits limits{.max_speed_m_per_s = 0.5,
                                .max_yaw_rate_rad_per_s = 0.4,
                                .max_accel_m_per_s2 = 1.0,
                                .max_yaw_accel_rad_per_s2 = 2.0};
  const Eigen::Vector3d rest = Eigen::Vector3d::Zero();
  // dt = 1 s: the acceleration limits (1 m/s, 2 rad/s per step) do not bind here.
  // Within the limits: unchanged.
  EXPECT_TRUE(NearEach(LimitBaseVelocity(Eigen::Vector3d(0.2, -0.1, 0.3),
                                         Eigen::Vector3d(0.1, 0, 0), rest, 1.0, limits),
                       Eigen::Vector3d(0.3, -0.1, 0.3), 1e-16));
  // Quality (0, 1) on repel (0.3, 0): |(0.3, alpha)| = 0.5 at alpha = 0.4: (0.3, 0.4).
  // Yaw 0.7 clamped to 0.4.
  EXPECT_TRUE(NearEach(
      LimitBaseVelocity(Eigen::Vector3d(0, 1, 0.7), Eigen::Vector3d(0.3, 0, 0), rest, 1.0, limits),
      Eigen::Vector3d(0.3, 0.4, 0.4), 1e-16));
  // Repel (0.6, 0.8) alone is too fast: scaled to 0.5, (0.3, 0.4); the quality part dropped.
  EXPECT_TRUE(NearEach(LimitBaseVelocity(Eigen::Vector3d(5, 5, -0.9), Eigen::Vector3d(0.6, 0.8, 0),
                                         rest, 1.0, limits),
                       Eigen::Vector3d(0.3, 0.4, -0.4), 1e-16));
  // dt = 0.1 s from (0, 0, 0.1): the target (0.3, 0.4, 0.4) is 0.5 m/s away, the step may be
  // 0.1 m/s: (0.06, 0.08); the yaw may change by 0.2 rad/s: 0.3.
  EXPECT_TRUE(NearEach(LimitBaseVelocity(Eigen::Vector3d(0.3, 0.4, 0.7), rest,
                                         Eigen::Vector3d(0, 0, 0.1), 0.1, limits),
                       Eigen::Vector3d(0.06, 0.08, 0.3), 1e-16));
  // Braking from (0.5, 0, -0.4) towards rest: 0.1 m/s and 0.2 rad/s per 0.1 s step.
  EXPECT_TRUE(NearEach(LimitBaseVelocity(rest, rest, Eigen::Vector3d(0.5, 0, -0.4), 0.1, limits),
                       Eigen::Vector3d(0.4, 0, -0.2), 1e-16));

  // ComputeBaseCommand applies exactly these limits to its parts.
  BaseLawParams params = GantryParams();
  params.limits = limits;
  params.limits.max_speed_m_per_s = 0.05;
  params.zone.gain_m_per_s = 0.4;
  BaseLawInput input = GantryInput();
  AddGantryLink(0.05, Eigen::Vector3d(0.6, 0.8, 0), &input);
  const Eigen::Vector3d previous(0.01, -0.02, 0.03);
  const BaseCommand command = ComputeBaseCommand(input, params, previous, 0.01);
  EXPECT_TRUE(NearEach(
      command.b_dot_W,
      LimitBaseVelocity(command.quality_velocity, command.repel_W, previous, 0.01, params.limits),
      0));
  EXPECT_LE((command.b_dot_W - previous).head<2>().norm(), 0.01 * (1 + 1e-12));
}

TEST(MobileBaseTest, NonFiniteInputBrakesWithinTheLimits) {
  BaseLawParams params = GantryParams();
  params.limits.max_accel_m_per_s2 = 1;
  params.limits.max_yaw_accel_rad_per_s2 = 1;
  BaseLawInput input = GantryInput();
  input.q(1) = std::nan("");
  const BaseCommand command =
      ComputeBaseCommand(input, params, Eigen::Vector3d(0.1, 0, 0.05), 0.01);
  EXPECT_FALSE(command.finite);
  EXPECT_TRUE(NearEach(command.b_dot_W, Eigen::Vector3d(0.09, 0, 0.04), 1e-16));
  // A NaN distance, too.
  input = GantryInput();
  AddGantryLink(0.1, Eigen::Vector3d::UnitX(), &input);
  input.links[0].distance_m = std::nan("");
  EXPECT_FALSE(ComputeBaseCommand(input, params, Eigen::Vector3d::Zero(), 0.01).finite);
  // num_links outside [0, kMaxZoneLinks] is clamped into it.
  input = GantryInput();
  input.num_links = -3;
  EXPECT_EQ(GantryCommand(input, params).active_links, 0);
}

TEST(MobileBaseTest, ValidateNamesFieldValueAndExpectation) {
  EXPECT_EQ(GantryParams().Validate(), kValid);
  // kAlways needs no threshold or band.
  EXPECT_EQ(BaseQualityParams{}.Validate(), kValid);
  BaseQualityParams quality{};
  quality.gain_xy_m2_per_s = -1;
  EXPECT_EQ(quality.Validate(), Problem("gain_xy_m2_per_s", "-1", "a finite value >= 0"));
  quality = {.mode = QualityMode::kNearLimits, .threshold = 0.1, .band = 0.02};
  EXPECT_EQ(quality.Validate(), Problem("threshold", "0.1", "a finite value <= 0"));
  quality.threshold = -0.01;
  quality.band = 0;
  EXPECT_EQ(quality.Validate(), Problem("band", "0", "a finite value > 0"));
  EXPECT_EQ(ZoneRepulsionParams{}.Validate(), Problem("influence_m", "0", "a finite value > 0"));
  EXPECT_EQ((ZoneRepulsionParams{.influence_m = 0.1, .gain_m_per_s = -2}).Validate(),
            Problem("gain_m_per_s", "-2", "a finite value >= 0"));
  EXPECT_EQ(BaseMotionLimits{}.Validate(), Problem("max_speed_m_per_s", "0", "a finite value > 0"));
  EXPECT_EQ((BaseMotionLimits{.max_speed_m_per_s = 1,
                              .max_yaw_rate_rad_per_s = 1,
                              .max_accel_m_per_s2 = 1,
                              .max_yaw_accel_rad_per_s2 = INFINITY})
                .Validate(),
            Problem("max_yaw_accel_rad_per_s2", "inf", "a finite value > 0"));

  BaseLawParams params = GantryParams();
  params.quality = quality;
  EXPECT_EQ(params.Validate(), Problem("quality.band", "0", "a finite value > 0"));
  params = GantryParams();
  params.zone.influence_m = -1;
  EXPECT_EQ(params.Validate(), Problem("zone.influence_m", "-1", "a finite value > 0"));
  params = GantryParams();
  params.limits.max_accel_m_per_s2 = 0;
  EXPECT_EQ(params.Validate(), Problem("limits.max_accel_m_per_s2", "0", "a finite value > 0"));
  params = GantryParams();
  params.arm_limits = JointLimits{};
  EXPECT_EQ(params.Validate(), Problem("arm_limits.lower", "0 entries", "1 to 7 entries"));
  params = GantryParams();
  params.arm_limits.upper(1) = -2;
  EXPECT_EQ(params.Validate(), Problem("arm_limits.upper[1]", "-2", "> arm_limits.lower[1] (-1)"));
  params = GantryParams();
  params.arm_limits.upper = Vec({1, 1});
  EXPECT_EQ(params.Validate(), Problem("arm_limits.upper", "2 entries", "3 entries"));
  params = GantryParams();
  params.pinv_damping = -0.1;
  EXPECT_EQ(params.Validate(), Problem("pinv_damping", "-0.1", "a finite value >= 0"));
}

TEST(MobileBaseTest, ComputeBaseCommandAllocatesNothing) {
  // 7 joints, every link slot used, some active: the largest cycle.
  BaseLawInput input;
  input.q = Vec({0.3, -0.8, 1.1, 1.5, -0.4, 0.9, 0.2});
  input.J_arm_WE = SevenJointJacobian();
  input.p_WE = Eigen::Vector3d(0.7, 0.3, 1.0);
  input.p_WP = Eigen::Vector3d(0.1, -0.2, 0);
  input.num_links = kMaxZoneLinks;
  for (int i = 0; i < kMaxZoneLinks; ++i) {
    ZoneLinkInput& link = input.links[static_cast<std::size_t>(i)];
    link.distance_m = -0.02 + 0.05 * i;
    link.n_W = Eigen::Vector3d(std::cos(i), std::sin(i), 0);
    link.p_zone_W = Eigen::Vector3d(0.1 * i, 0, 0.4);
    link.p_link_W = link.p_zone_W + link.distance_m * link.n_W;
    link.Jp_link = SevenJointJacobian().topRows<3>() * (0.1 + 0.1 * i);
  }
  BaseLawParams params = GantryParams();
  params.quality.mode = QualityMode::kNearLimits;
  params.quality.band = 0.05;
  params.arm_limits = SevenJointLimits();
  params.pinv_damping = 0.01;
  params.zone.gain_m_per_s = 0.3;
  const BaseJacobian J_bE = BaseMotionJacobian(input.p_WE, input.p_WP);
  Eigen::Vector3d b_dot = Eigen::Vector3d::Zero();
  Twist6 arm = Twist6::Zero();
  int active = 0;

  test_support::AllocationCounter counter;
  for (int cycle = 0; cycle < 20; ++cycle) {
    input.q(0) += 0.001;
    const BaseCommand command = ComputeBaseCommand(input, params, b_dot, 0.001);
    b_dot = command.b_dot_W;
    active = command.active_links;
    arm = CompensatedArmTwist(arm, J_bE, b_dot);
  }
  EXPECT_EQ(counter.Stop(), 0) << "the base law allocated";
  EXPECT_GT(active, 0);
  EXPECT_GT(b_dot.norm(), 0);
  EXPECT_TRUE(b_dot.allFinite() && arm.allFinite());
}

}  // namespace
}  // namespace ajar::controller
