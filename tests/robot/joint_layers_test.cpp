// The robot's low-level joint layers (sim/robot/src/joint_layers.cpp) on the planar arm of
// planar_arm.h, every torque worked out by hand from its M(q) and g(q): the joint impedance of a
// torque-controlled arm and the computed-torque servo of a velocity-controlled one.
#include "ajar/robot/joint_layers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>

#include "ajar/controller/config_error.h"
#include "allocation_counter.h"
#include "planar_arm.h"

namespace ajar::robot {
namespace {

using controller::VectorJ;
using test_support::PlanarArm;
using test_support::PlanarGravity_W;
using test_support::PlanarGravityTorques;
using test_support::PlanarMassMatrix;
using test_support::Q2;
using test_support::kPlanarG;

constexpr double kTol = 1e-12;
constexpr double kDt = 0.001;  // s

// Link 1 straight up, link 2 horizontal: c2 = 0, so M = [1.7, 0.35; 0.35, 0.35], and
// g = |g| (0.5, 0.5): link 1's COM stands above joint 1 (no lever), link 2's is 0.5 m out from
// both joints.
const VectorJ kQ = Q2(M_PI / 2, -M_PI / 2);

TEST(PlanarArmTest, TheHandWrittenModelIsTheChainsModel) {
  // The formulas of planar_arm.h against geometry's, once, so the tests below may use either.
  const geometry::KinematicChain chain = PlanarArm();
  geometry::KinematicsData data(chain);
  geometry::ForwardKinematics(chain, Eigen::Isometry3d::Identity(), kQ, &data);
  controller::MatrixJ M(2, 2);
  geometry::MassMatrix(chain, data, &M);
  VectorJ g(2);
  geometry::GravityTorques(chain, data, PlanarGravity_W(), &g);
  EXPECT_LT((M - PlanarMassMatrix(kQ)).norm(), kTol) << M;
  EXPECT_LT((g - PlanarGravityTorques(kQ)).norm(), kTol) << g.transpose();
  EXPECT_NEAR(g[0], 0.5 * kPlanarG, kTol);
  EXPECT_NEAR(g[1], 0.5 * kPlanarG, kTol);
  EXPECT_NEAR(M(0, 0), 1.7, kTol);
  EXPECT_NEAR(M(0, 1), 0.35, kTol);
}

// ---------------------------------------------------------------------------------------------
// JointImpedanceLayer: tau = K (q_d - q) - D qdot + g(q), D_ii = 2 zeta sqrt(K m_ii) with
// m_ii = 1 / (M^-1)_ii, saturated at 30 N m. At kQ, det M = 1.7 0.35 - 0.35^2 = 0.4725, so
// m_11 = det / M_22 = 1.35 and m_22 = det / M_11 = 0.4725 / 1.7 (not M's diagonal, 1.7 and 0.35).

ControllerParams Impedance(double stiffness_Nm_per_rad, double damping_ratio) {
  ControllerParams params;
  params.impedance.stiffness_Nm_per_rad = stiffness_Nm_per_rad;
  params.impedance.damping_ratio = damping_ratio;
  return params;
}

TEST(JointImpedanceLayerTest, SpringDamperAndGravityWorkedOutByHand) {
  const geometry::KinematicChain chain = PlanarArm();
  JointImpedanceLayer layer(chain, Impedance(100, 0.7), PlanarGravity_W(), kDt);
  const VectorJ q_d = kQ + Q2(0.01, -0.02), qdot = Q2(0.1, -0.2);
  const VectorJ& tau = layer.Update(kQ, qdot, q_d, Eigen::Isometry3d::Identity());
  const double D1 = 2 * 0.7 * std::sqrt(100 * 1.35), D2 = 2 * 0.7 * std::sqrt(100 * 0.4725 / 1.7);
  const Eigen::Vector2d expected(100 * 0.01 - D1 * 0.1 + 0.5 * kPlanarG,
                                 100 * -0.02 - D2 * -0.2 + 0.5 * kPlanarG);
  EXPECT_LT((tau - expected).norm(), 1e-12) << tau.transpose() << " vs " << expected.transpose();
  EXPECT_EQ(layer.saturated_joints(), 0);
}

// Holding the set-point where the arm is: gravity alone, from the base's pose (turned by 90 deg,
// W's -y is the base's -x: -|g| (1.5 s1 + 0.5 s12, 0.5 s12) = (-1.5 |g|, 0)).
TEST(JointImpedanceLayerTest, AtTheSetPointItHoldsGravitySeenFromTheBase) {
  const geometry::KinematicChain chain = PlanarArm();
  JointImpedanceLayer layer(chain, Impedance(100, 0.7), PlanarGravity_W(), kDt);
  const VectorJ& tau = layer.Update(kQ, VectorJ::Zero(2), kQ, Eigen::Isometry3d::Identity());
  EXPECT_LT((tau - Eigen::Vector2d(0.5 * kPlanarG, 0.5 * kPlanarG)).norm(), 1e-12);
  const Eigen::Isometry3d X_WB(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  const VectorJ& turned = layer.Update(kQ, VectorJ::Zero(2), kQ, X_WB);
  EXPECT_LT((turned - Eigen::Vector2d(-1.5 * kPlanarG, 0)).norm(), 1e-12) << turned.transpose();
}

// 0.3 rad of deflection on joint 1 asks 30 + 4.9 N m: held at the 30 N m effort limit; joint 2
// (gravity alone) is not. Both over: both held, each at its own sign.
TEST(JointImpedanceLayerTest, TheTorqueIsSaturatedAtTheEffortLimits) {
  const geometry::KinematicChain chain = PlanarArm();
  JointImpedanceLayer layer(chain, Impedance(100, 0.7), PlanarGravity_W(), kDt);
  const VectorJ& tau = layer.Update(kQ, VectorJ::Zero(2), kQ + Q2(0.3, 0), Eigen::Isometry3d::Identity());
  EXPECT_EQ(tau[0], 30.0);
  EXPECT_NEAR(tau[1], 0.5 * kPlanarG, 1e-12);
  EXPECT_EQ(layer.saturated_joints(), 1);
  const VectorJ& both = layer.Update(kQ, VectorJ::Zero(2), kQ + Q2(0.5, -0.5), Eigen::Isometry3d::Identity());
  EXPECT_EQ(both[0], 30.0);
  EXPECT_EQ(both[1], -30.0);
  EXPECT_EQ(layer.saturated_joints(), 2);
}

// The layer checks what it is handed, once, and says which field: a damping ratio of 0 would
// leave the arm undamped.
TEST(JointImpedanceLayerTest, ParametersItCannotUseAreAConfigErrorNamingTheField) {
  const geometry::KinematicChain chain = PlanarArm();
  try {
    JointImpedanceLayer layer(chain, Impedance(100, 0), PlanarGravity_W(), kDt);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "damping_ratio");
    EXPECT_EQ(e.value(), "0");
    EXPECT_EQ(e.file(), "JointImpedanceLayer");
  }
}

TEST(JointImpedanceLayerTest, UpdateDoesNotAllocate) {
  const geometry::KinematicChain chain = PlanarArm();
  JointImpedanceLayer layer(chain, Impedance(100, 0.7), PlanarGravity_W(), kDt);
  VectorJ q = kQ;
  const VectorJ qdot = Q2(0.1, -0.1);
  test_support::AllocationCounter counter;
  double sum = 0;
  for (int k = 0; k < 100; ++k) {
    q += kDt * qdot;
    sum += layer.Update(q, qdot, kQ, Eigen::Isometry3d::Identity())[0];
  }
  EXPECT_EQ(counter.Stop(), 0);
  EXPECT_TRUE(std::isfinite(sum));
}

// ---------------------------------------------------------------------------------------------
// JointServo: q_ref += qdot_cmd dt within the tracking bound and the limits, then
// tau = M (w^2 (q_ref - q) + 2 zeta w (qdot_ref - qdot)) + g, saturated at 30 N m.

JointServoSpec Servo(double bandwidth_hz = 5, double zeta = 1, double bound_rad = 0.05) {
  JointServoSpec spec;
  spec.bandwidth_hz = bandwidth_hz;
  spec.damping_ratio = zeta;
  spec.max_tracking_error_rad = bound_rad;
  return spec;
}

TEST(JointServoTest, HeldStillItHoldsGravity) {
  const geometry::KinematicChain chain = PlanarArm();
  JointServo servo(chain, Servo(), PlanarGravity_W(), kDt);
  servo.Reset(kQ);
  const VectorJ& tau = servo.Update(kQ, VectorJ::Zero(2), VectorJ::Zero(2), Eigen::Isometry3d::Identity());
  EXPECT_LT((tau - Eigen::Vector2d(0.5 * kPlanarG, 0.5 * kPlanarG)).norm(), kTol) << tau.transpose();
  EXPECT_EQ(servo.q_ref(), kQ);
}

// One step of a velocity command from rest: q_ref moves by qdot_cmd dt and the acceleration
// asked for is w^2 qdot_cmd dt + 2 zeta w qdot_cmd, made a torque by M(q), plus g(q).
TEST(JointServoTest, ComputedTorqueOfAVelocityCommandFromRest) {
  const geometry::KinematicChain chain = PlanarArm();
  const double w = 2 * M_PI * 5;
  JointServo servo(chain, Servo(5, 1), PlanarGravity_W(), kDt);
  servo.Reset(kQ);
  const VectorJ qdot_cmd = Q2(0.05, -0.1);
  const VectorJ& tau = servo.Update(kQ, VectorJ::Zero(2), qdot_cmd, Eigen::Isometry3d::Identity());
  EXPECT_LT((servo.q_ref() - (kQ + kDt * qdot_cmd)).norm(), kTol);
  const Eigen::Vector2d a = (w * w * kDt + 2 * w) * Eigen::Vector2d(0.05, -0.1);
  const Eigen::Matrix2d M = (Eigen::Matrix2d() << 1.7, 0.35, 0.35, 0.35).finished();
  const Eigen::Vector2d expected = M * a + Eigen::Vector2d(0.5 * kPlanarG, 0.5 * kPlanarG);
  EXPECT_LT((tau - expected).norm(), 1e-11) << tau.transpose() << " vs " << expected.transpose();
}

// Moving already: the damper acts on the velocity error qdot_cmd - qdot (zeta 0.5 here), the
// spring on the reference carried from the previous step.
TEST(JointServoTest, TheDamperActsOnTheVelocityErrorAndTheSpringOnTheReference) {
  const geometry::KinematicChain chain = PlanarArm();
  const double w = 2 * M_PI * 8;
  JointServo servo(chain, Servo(8, 0.5), PlanarGravity_W(), kDt);
  servo.Reset(kQ);
  const VectorJ q = kQ + Q2(-0.002, 0.001);  // the arm lags the reference by 2 and -1 mrad
  const VectorJ qdot = Q2(0.03, 0.02), qdot_cmd = Q2(0.1, -0.05);
  const VectorJ& tau = servo.Update(q, qdot, qdot_cmd, Eigen::Isometry3d::Identity());
  const VectorJ q_ref = kQ + kDt * qdot_cmd;
  EXPECT_LT((servo.q_ref() - q_ref).norm(), kTol);
  const Eigen::Vector2d a = w * w * (q_ref - q) + 2 * 0.5 * w * (qdot_cmd - qdot);
  const Eigen::Vector2d expected = PlanarMassMatrix(q) * a + PlanarGravityTorques(q);
  EXPECT_LT((tau - expected).norm(), 1e-11) << tau.transpose() << " vs " << expected.transpose();
}

// Gravity is the world's, seen from the arm's base: with the base turned by 90 deg about z, W's
// -y is the base's -x, and the holding torques are -|g| (1.5 s1 + 0.5 s12, 0.5 s12) = (-1.5 |g|, 0).
TEST(JointServoTest, GravityIsTurnedIntoTheBaseFrame) {
  const geometry::KinematicChain chain = PlanarArm();
  JointServo servo(chain, Servo(), PlanarGravity_W(), kDt);
  servo.Reset(kQ);
  const Eigen::Isometry3d X_WB(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  const VectorJ& tau = servo.Update(kQ, VectorJ::Zero(2), VectorJ::Zero(2), X_WB);
  EXPECT_LT((tau - Eigen::Vector2d(-1.5 * kPlanarG, 0)).norm(), kTol) << tau.transpose();
}

// A blocked arm: the reference runs ahead at the command but stops max_tracking_error from q
// (a real servo's following-error bound), and the torque is what that error asks for, within the
// effort limits.
TEST(JointServoTest, TheReferenceStaysWithinTheTrackingErrorOfTheArm) {
  const geometry::KinematicChain chain = PlanarArm();
  const double w = 2 * M_PI * 1;
  JointServo servo(chain, Servo(1, 1, 0.05), PlanarGravity_W(), kDt);
  servo.Reset(kQ);
  const VectorJ qdot_cmd = Q2(1, -1);
  for (int k = 0; k < 100; ++k) servo.Update(kQ, VectorJ::Zero(2), qdot_cmd, Eigen::Isometry3d::Identity());
  EXPECT_LT((servo.q_ref() - (kQ + Q2(0.05, -0.05))).norm(), kTol) << servo.q_ref().transpose();
  // 1 Hz: w^2 0.05 + 2 w = 2.0 + 12.6 rad/s^2 per joint, opposite signs; the torque fits.
  const VectorJ& tau = servo.Update(kQ, VectorJ::Zero(2), qdot_cmd, Eigen::Isometry3d::Identity());
  const Eigen::Vector2d a = (w * w * 0.05 + 2 * w) * Eigen::Vector2d(1, -1);
  const Eigen::Vector2d expected = PlanarMassMatrix(kQ) * a + PlanarGravityTorques(kQ);
  ASSERT_LT(expected.cwiseAbs().maxCoeff(), 30);
  EXPECT_LT((tau - expected).norm(), 1e-11) << tau.transpose();
  // The arm moves on: the reference is held within the bound of where it went.
  const VectorJ q_moved = kQ + Q2(0.2, 0);
  servo.Update(q_moved, VectorJ::Zero(2), qdot_cmd, Eigen::Isometry3d::Identity());
  // Joint 1's reference was 0.15 rad behind the arm: it is pulled up to 0.05 behind.
  EXPECT_LT((servo.q_ref() - (q_moved + Q2(-0.05, -0.05))).norm(), kTol) << servo.q_ref().transpose();
}

TEST(JointServoTest, TheTorqueIsSaturatedAtTheEffortLimits) {
  const geometry::KinematicChain chain = PlanarArm();
  // 20 Hz and a 0.05 rad error: M w^2 0.05 is about 1.4e3 N m on joint 1, far beyond 30 N m.
  JointServo servo(chain, Servo(20, 1, 0.05), PlanarGravity_W(), kDt);
  servo.Reset(kQ + Q2(0.05, -0.05));
  const VectorJ& tau = servo.Update(kQ, VectorJ::Zero(2), VectorJ::Zero(2), Eigen::Isometry3d::Identity());
  // a = w^2 (0.05, -0.05): M a = w^2 0.05 (1.35, 0): joint 1 saturates up, joint 2 holds gravity.
  EXPECT_EQ(tau[0], 30.0);
  EXPECT_NEAR(tau[1], 0.5 * kPlanarG, 1e-9);
}

// At a joint limit the reference stops there and the damper's reference speed is zero: the servo
// brakes the joint onto the limit instead of driving it into the stop. Commanded away from the
// limit, it moves as usual.
TEST(JointServoTest, ItBrakesOntoAJointLimit) {
  const geometry::KinematicChain chain = PlanarArm();
  const double w = 2 * M_PI * 2;
  JointServo servo(chain, Servo(2, 1, 0.05), PlanarGravity_W(), kDt);
  const VectorJ q = Q2(2.5 - 0.0004, -M_PI / 2);  // 0.4 mrad below joint 1's upper limit
  const VectorJ qdot = Q2(0.05, 0);
  servo.Reset(q);
  const VectorJ& tau = servo.Update(q, qdot, Q2(1, 0), Eigen::Isometry3d::Identity());
  EXPECT_EQ(servo.q_ref()[0], 2.5);  // q + 1 mrad would be beyond it
  const Eigen::Vector2d a(w * w * 0.0004 + 2 * w * (0 - 0.05), 0);
  const Eigen::Vector2d expected = PlanarMassMatrix(q) * a + PlanarGravityTorques(q);
  ASSERT_LT(expected.cwiseAbs().maxCoeff(), 30);
  EXPECT_LT((tau - expected).norm(), 1e-10) << tau.transpose() << " vs " << expected.transpose();
  EXPECT_LT(a[0], 0);  // braking
  // Away from the limit: the reference moves and the damper follows the command.
  const VectorJ& away = servo.Update(q, qdot, Q2(-0.1, 0), Eigen::Isometry3d::Identity());
  EXPECT_NEAR(servo.q_ref()[0], 2.5 - 0.0001, kTol);
  const Eigen::Vector2d a_away(w * w * (2.5 - 0.0001 - q[0]) + 2 * w * (-0.1 - 0.05), 0);
  const Eigen::Vector2d expected_away = PlanarMassMatrix(q) * a_away + PlanarGravityTorques(q);
  ASSERT_LT(expected_away.cwiseAbs().maxCoeff(), 30);
  EXPECT_LT((away - expected_away).norm(), 1e-10) << away.transpose() << " vs " << expected_away.transpose();
}

TEST(JointServoTest, ASpecItCannotUseIsAConfigErrorNamingTheField) {
  const geometry::KinematicChain chain = PlanarArm();
  for (const auto& [spec, field] : {std::pair{Servo(0, 1, 0.05), "bandwidth_hz"},
                                    std::pair{Servo(5, -1, 0.05), "damping_ratio"},
                                    std::pair{Servo(5, 1, 0), "max_tracking_error_rad"}}) {
    try {
      JointServo servo(chain, spec, PlanarGravity_W(), kDt);
      ADD_FAILURE() << field << ": expected a ConfigError";
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.field(), field);
      EXPECT_EQ(e.expected(), "a finite value > 0");
      EXPECT_EQ(e.file(), "JointServo");
    }
  }
}

TEST(JointServoTest, UpdateDoesNotAllocate) {
  const geometry::KinematicChain chain = PlanarArm();
  JointServo servo(chain, Servo(), PlanarGravity_W(), kDt);
  servo.Reset(kQ);
  VectorJ q = kQ;
  const VectorJ qdot = Q2(0.1, -0.1);
  test_support::AllocationCounter counter;
  double sum = 0;
  for (int k = 0; k < 100; ++k) {
    q += kDt * qdot;
    sum += servo.Update(q, qdot, qdot, Eigen::Isometry3d::Identity())[0];
  }
  EXPECT_EQ(counter.Stop(), 0);
  EXPECT_TRUE(std::isfinite(sum));
}

// ---------------------------------------------------------------------------------------------
// The stiffness bound (law_params.h's ImpedanceStiffness). h_lim(0.7) = 2 (sqrt(1.49) - 0.7) =
// 1.0413111231467; h_lim(1) = 2 (sqrt(2) - 1). On the planar arm (M11 = 1.7 + c2,
// M12 = 0.35 + 0.5 c2, M22 = 0.35) the joint inertias m_11 = M11 - M12^2 / M22 and
// m_22 = M22 - M12^2 / M11 are smallest with the arm stretched (c2 = 1, the zero configuration):
// m_11 = 2.7 - 0.7225 / 0.35 = 0.635714..., m_22 = 0.35 - 0.7225 / 2.7 = 0.082407...

TEST(ImpedanceStiffnessTest, TheStabilityLimitWorkedOutByHand) {
  EXPECT_NEAR(ImpedanceStabilityLimit(0.7), 1.0413111231467, 1e-12);
  EXPECT_NEAR(ImpedanceStabilityLimit(1.0), 2 * (std::sqrt(2.0) - 1), 1e-12);
  // At h_lim the step's characteristic polynomial has the root -1: 1 + tr + det = 0.
  for (const double zeta : {0.1, 0.7, 2.0}) {
    const double h = ImpedanceStabilityLimit(zeta);
    EXPECT_NEAR(1 + (2 - 2 * zeta * h - h * h) + (1 - 2 * zeta * h), 0, 1e-12) << zeta;
  }
}

TEST(ImpedanceStiffnessTest, EachJointIsBoundedByItsSmallestInertia) {
  const geometry::KinematicChain chain = PlanarArm();
  const double m11 = 2.7 - 0.7225 / 0.35, m22 = 0.35 - 0.7225 / 2.7;
  const double h = kImpedanceStabilityShare * ImpedanceStabilityLimit(0.7);
  const double scale = h * h / (kDt * kDt);
  const ImpedanceStiffness stiffness =
      ImpedanceStiffnessOf(Impedance(1e5, 0.7).impedance, chain, kDt);
  EXPECT_NEAR(stiffness.min_inertia_kg_m2[0], m11, 1e-12);
  EXPECT_NEAR(stiffness.min_inertia_kg_m2[1], m22, 1e-12);
  EXPECT_NEAR(stiffness.limit_Nm_per_rad[0], m11 * scale, 1e-6);  // 387745 N m/rad
  EXPECT_NEAR(stiffness.limit_Nm_per_rad[1], m22 * scale, 1e-6);  // 50263 N m/rad
  EXPECT_EQ(stiffness.applied_Nm_per_rad[0], 1e5);                // below its limit
  EXPECT_NEAR(stiffness.applied_Nm_per_rad[1], m22 * scale, 1e-6);
  EXPECT_TRUE(stiffness.bounded());
  EXPECT_EQ(stiffness.Describe(chain, kDt),
            "joint stiffness bounded by the stability limit at 1000 Hz: j2 100000 -> 5.026e+04 "
            "N m/rad (8.24e-02 kg m^2)");
}

TEST(ImpedanceStiffnessTest, AHeavierArmIsBoundedByItsOwnInertiaNotOneSeenBefore) {
  // The sampled inertias are remembered per chain for the episodes of one robot; twice the
  // masses and inertias make every effective inertia twice, and the memo must not answer for it.
  const geometry::KinematicChain chain = PlanarArm();
  std::string heavy_urdf = test_support::kPlanarArmUrdf;
  const auto replace_all = [&heavy_urdf](const std::string& from, const std::string& to) {
    for (std::size_t at = 0; (at = heavy_urdf.find(from, at)) != std::string::npos; at += to.size())
      heavy_urdf.replace(at, from.size(), to);
  };
  replace_all("<mass value=\"1\"/>", "<mass value=\"2\"/>");
  replace_all("ixx=\"0.01\"", "ixx=\"0.02\"");
  replace_all("iyy=\"0.01\"", "iyy=\"0.02\"");
  replace_all("izz=\"0.1\"", "izz=\"0.2\"");
  const geometry::KinematicChain heavy =
      geometry::KinematicChain::FromUrdfString(heavy_urdf, "base", "tip", "heavy.urdf");
  const ImpedanceParams impedance = Impedance(1e5, 0.7).impedance;
  const ImpedanceStiffness light = ImpedanceStiffnessOf(impedance, chain, kDt);
  const ImpedanceStiffness doubled = ImpedanceStiffnessOf(impedance, heavy, kDt);
  const ImpedanceStiffness again = ImpedanceStiffnessOf(impedance, chain, kDt);
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(doubled.min_inertia_kg_m2[i], 2 * light.min_inertia_kg_m2[i], 1e-12) << i;
    EXPECT_EQ(again.min_inertia_kg_m2[i], light.min_inertia_kg_m2[i]) << i;
  }
}

TEST(ImpedanceStiffnessTest, BelowTheLimitTheFilesStiffnessIsAppliedAsItIs) {
  const geometry::KinematicChain chain = PlanarArm();
  const ImpedanceStiffness stiffness =
      ImpedanceStiffnessOf(Impedance(100, 0.7).impedance, chain, kDt);
  EXPECT_FALSE(stiffness.bounded());
  EXPECT_EQ(stiffness.applied_Nm_per_rad, stiffness.requested_Nm_per_rad);
  EXPECT_EQ(stiffness.Describe(chain, kDt), "");
}

TEST(ImpedanceStiffnessTest, TheLayerAppliesTheBoundedStiffnessItReports) {
  // At rest 0.1 mrad from the set-point on j2: tau_2 = K_2 1e-4 + g_2 (5.0 + 4.9 N m, unsaturated).
  const geometry::KinematicChain chain = PlanarArm();
  ControllerParams params = Impedance(1e5, 0.7);
  JointImpedanceLayer layer(chain, params, PlanarGravity_W(), kDt);
  const VectorJ q_d = kQ + Q2(0, 1e-4);
  const VectorJ tau = layer.Update(kQ, VectorJ::Zero(2), q_d, Eigen::Isometry3d::Identity());
  EXPECT_NEAR(tau[1] - PlanarGravityTorques(kQ)[1],
              layer.stiffness().applied_Nm_per_rad[1] * 1e-4, 1e-9);
  EXPECT_LT(layer.stiffness().applied_Nm_per_rad[1], 1e5);
}

}  // namespace
}  // namespace ajar::robot
