// The joint-impedance arm's control stack (sim/robot/src/setpoint_robot_controller.cpp) on the
// planar arm of planar_arm.h with parameters written here: its first commands worked out by hand
// from eqs. (6)-(7) and from the baseline's eq. (4), the telemetry it reports, the stall verdict
// of a blocked arm, and a control cycle that allocates nothing.
#include "ajar/robot/setpoint_robot_controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <tuple>

#include "allocation_counter.h"
#include "planar_arm.h"

namespace ajar::robot {
namespace {

using controller::StallVerdict;
using controller::VectorJ;
using test_support::PlanarArm;
using test_support::PlanarJacobian_B;
using test_support::Q2;

constexpr double kDt = 0.001;
constexpr double kK = 100;       // K_q, N m/rad on both joints
constexpr double kKappa = 20;    // kappa_d, N/s
constexpr double kLambda = 0.01; // pinv_damping
constexpr double kNu = 0.05;     // the baseline's nu_d, m/s

// Every section of a parameter file, written here. The posture term and the start-up search are
// off (each has its own tests in controller/), so the set-point is eqs. (6)-(7) alone.
ControllerParams Params() {
  ControllerParams p;
  p.pinv_damping = kLambda;
  p.setpoint_limit_margin_rad = 0.05;
  p.estimator.window_size = 10;
  p.estimator.deadband_m_per_s = 0.003;
  p.impedance.stiffness_Nm_per_rad = kK;
  p.impedance.damping_ratio = 0.7;
  p.force_limit.limit_N = 30;
  p.force_limit.band_N = 5;
  p.null_space.gain_per_s = 0;
  p.null_space.max_speed_rad_per_s = 0.5;
  p.startup_search.enabled = false;
  p.startup_search.stall_scale = 0.1;  // the stall monitor's "at the force limit" too
  p.give_up.time_s = 0.2;
  p.give_up.travel_m = 0.002;
  p.joint.kappa_d_N_per_s = kKappa;
  p.joint.k_cor_per_s = 5;
  p.follow.nu_d_m_per_s = kNu;
  p.follow.k_cor_per_s = 5;
  return p;
}

// Link 1 straight up, link 2 along +x: the hand at (1, 1) and J_p = [-1, 0; 1, 1; 0, 0].
const VectorJ kQ = Q2(M_PI / 2, -M_PI / 2);
// The first guess, unit: J_p^T d = (-0.6 + 0.8, 0.8) = (0.2, 0.8).
const Eigen::Vector3d kGuess_W(0.6, 0.8, 0);
const Eigen::Vector3d kGravity_W(0, -test_support::kPlanarG, 0);  // along -y, as planar_arm.h's g(q)

RobotState AtRest(const VectorJ& q) {
  RobotState state;
  state.q = q;
  state.qdot = VectorJ::Zero(q.size());
  return state;
}

TaskHint Guess(const Eigen::Vector3d& d_W) {
  TaskHint hint;
  hint.initial_direction_W = d_W;
  return hint;
}

// (A + lambda^2 I)^-1 A x for the planar part of J_p J_p^T at kQ, A = [1, -1; -1, 2]: the force
// StaticForceFromTorque reads from a torque J_p^T x (its z row is zero: no force there).
Eigen::Vector3d DampedForce(const Eigen::Vector2d& x) {
  Eigen::Matrix2d A;
  A << 1, -1, -1, 2;
  const Eigen::Vector2d f = (A + kLambda * kLambda * Eigen::Matrix2d::Identity()).inverse() * A * x;
  return Eigen::Vector3d(f.x(), f.y(), 0);
}

TEST(PlanarSetpointTest, TheArmIsWhereTheFormulasSay) {
  EXPECT_LT((PlanarJacobian_B(kQ) - (Eigen::Matrix<double, 3, 2>() << -1, 0, 1, 1, 0, 0).finished())
                .norm(),
            1e-15);
  EXPECT_LT((test_support::PlanarHand_B(kQ) - Eigen::Vector3d(1, 1, 0)).norm(), 1e-15);
}

// Eq. (6) at rest: q_d = q, so there is no deflection, no force (s = 1) and no correction; the
// set-point moves by u dt with u = K_q^-1 J_p^T kappa_d d = (20 / 100) (0.2, 0.8) = (0.04, 0.16).
TEST(JointLawTest, TheFirstCommandIsQPlusUDtByEquationSix) {
  const geometry::KinematicChain chain = PlanarArm();
  SetpointRobotController controller(ControllerKind::kJoint, Params(), chain,
                                     Eigen::Isometry3d::Identity(), kGravity_W, kDt);
  const RobotState state = AtRest(kQ);
  controller.Start(state, Guess(kGuess_W));
  EXPECT_EQ(controller.telemetry().q_d, kQ);  // Start: no deflection
  RobotCommand command;
  controller.Update(state, &command);
  EXPECT_EQ(command.mode, CommandMode::kJointSetpoint);
  const VectorJ u = Q2(0.04, 0.16);
  EXPECT_LT((command.q_d_rad - (kQ + kDt * u)).norm(), 1e-14) << command.q_d_rad.transpose();

  // The telemetry of that cycle: the set-point, the guess standing in for the estimate (no
  // motion yet), the force it believed it applied before the step (none), full exploration.
  const ControllerTelemetry& t = controller.telemetry();
  EXPECT_EQ(t.q_d, command.q_d_rad);
  EXPECT_FALSE(t.estimate_valid);
  EXPECT_LT((t.d_hat_W - kGuess_W).norm(), 1e-15);
  EXPECT_LT((t.explore_W - kGuess_W).norm(), 1e-15);
  EXPECT_EQ(t.f_hat_WE, Eigen::Vector3d::Zero());
  EXPECT_EQ(t.exploration_scale, 1.0);
  EXPECT_FALSE(t.searching);
  EXPECT_EQ(t.verdict, StallVerdict::kWorking);
}

// The second cycle, the arm still: the deflection u dt is a torque K u dt = kappa_d dt J_p^T d,
// so the controller believes it pushes with kappa_d dt d = 0.02 N along the guess (damped by
// lambda); that deflection lies along d_hat_q, so eq. (7) corrects nothing; s is still 1.
TEST(JointLawTest, TheSecondCommandAddsTheSameStepAndReadsTheForceItBuilt) {
  const geometry::KinematicChain chain = PlanarArm();
  SetpointRobotController controller(ControllerKind::kJoint, Params(), chain,
                                     Eigen::Isometry3d::Identity(), kGravity_W, kDt);
  const RobotState state = AtRest(kQ);
  controller.Start(state, Guess(kGuess_W));
  RobotCommand command;
  controller.Update(state, &command);
  controller.Update(state, &command);
  const VectorJ u = Q2(0.04, 0.16);
  EXPECT_LT((command.q_d_rad - (kQ + 2 * kDt * u)).norm(), 1e-14) << command.q_d_rad.transpose();
  const Eigen::Vector3d f = DampedForce(kKappa * kDt * Eigen::Vector2d(0.6, 0.8));
  EXPECT_LT((controller.telemetry().f_hat_WE - f).norm(), 1e-12) << controller.telemetry().f_hat_WE.transpose();
  EXPECT_NEAR(f.norm(), 0.02, 1e-5);  // lambda's share is tiny
  EXPECT_EQ(controller.telemetry().exploration_scale, 1.0);  // (30 - 0.02) / 5 > 1
}

// The arm gave way across the pull (joint 1 turned 1 mrad): the deflection has a part across
// d_hat_q, which eq. (7) removes at k_cor, while eq. (6) explores with J_p at the new q.
TEST(JointLawTest, EquationSevenCorrectsTheDeflectionAcrossTheExplorationDirection) {
  const geometry::KinematicChain chain = PlanarArm();
  const ControllerParams params = Params();
  SetpointRobotController controller(ControllerKind::kJoint, params, chain,
                                     Eigen::Isometry3d::Identity(), kGravity_W, kDt);
  controller.Start(AtRest(kQ), Guess(kGuess_W));
  RobotCommand command;
  controller.Update(AtRest(kQ), &command);
  const VectorJ q_d1 = command.q_d_rad;
  const VectorJ q = kQ + Q2(0.001, 0);
  controller.Update(AtRest(q), &command);

  const Eigen::Matrix<double, 3, 2> J_p = PlanarJacobian_B(q);
  const Eigen::Vector2d u_exp = kKappa / kK * J_p.transpose() * kGuess_W;  // s = 1: |f| ~ 0.1 N
  const Eigen::Vector2d d_hat_q = u_exp.normalized();
  const Eigen::Vector2d dq = q_d1 - q;
  const Eigen::Vector2d u_cor = -params.joint.k_cor_per_s * (dq - d_hat_q.dot(dq) * d_hat_q);
  EXPECT_GT(u_cor.norm(), 1e-3);  // there is something to correct
  const VectorJ expected = q_d1 + kDt * (u_exp + u_cor);
  EXPECT_LT((command.q_d_rad - expected).norm(), 1e-14) << command.q_d_rad.transpose();
  EXPECT_EQ(controller.telemetry().exploration_scale, 1.0);
}

// The baseline at rest: p_d = p, so eq. (5) corrects nothing and eq. (4) moves q_d by
// J^# [nu_d d, 0] dt, J the 6 x 2 Jacobian (its angular row w_z = qdot1 + qdot2 asks for no
// rotation): J^# = (J^T J + lambda^2 I)^-1 J^T with J^T J = [2, 1; 1, 1] + [1, 1; 1, 1].
TEST(FollowLawTest, TheFirstCommandIsQPlusUDtByEquationFour) {
  const geometry::KinematicChain chain = PlanarArm();
  SetpointRobotController controller(ControllerKind::kFollow, Params(), chain,
                                     Eigen::Isometry3d::Identity(), kGravity_W, kDt);
  const RobotState state = AtRest(kQ);
  controller.Start(state, Guess(kGuess_W));
  RobotCommand command;
  controller.Update(state, &command);
  Eigen::Matrix2d JtJ;
  JtJ << 3, 2, 2, 2;
  const Eigen::Vector2d u =
      (JtJ + kLambda * kLambda * Eigen::Matrix2d::Identity()).inverse() * (kNu * Eigen::Vector2d(0.2, 0.8));
  // Undamped: 0.5 [2, -2; -2, 3] nu_d (0.2, 0.8) = nu_d (-0.6, 1.0).
  EXPECT_LT((u - kNu * Eigen::Vector2d(-0.6, 1.0)).norm(), 5e-5);
  EXPECT_EQ(command.mode, CommandMode::kJointSetpoint);
  EXPECT_LT((command.q_d_rad - (kQ + kDt * u)).norm(), 1e-14) << command.q_d_rad.transpose();
  EXPECT_EQ(controller.telemetry().f_hat_WE, Eigen::Vector3d::Zero());
  EXPECT_EQ(controller.telemetry().exploration_scale, 1.0);
  EXPECT_LT((controller.telemetry().explore_W - kGuess_W).norm(), 1e-15);
}

// A blocked arm (q never moves) at a low force limit, 2 N with a 1 N band: the force builds at
// kappa_d to 1 N, then slows towards 2 N; s falls to the stall scale 0.1 at 1.9 N, about 0.17 s
// in. Once nothing has moved for give_up.time_s = 0.2 s with the force there, the robot gives up:
// blocked, and stays so.
TEST(JointLawTest, ABlockedArmGivesUpAfterGiveUpTimeAtTheForceLimit) {
  const geometry::KinematicChain chain = PlanarArm();
  ControllerParams params = Params();
  params.force_limit.limit_N = 2;
  params.force_limit.band_N = 1;
  SetpointRobotController controller(ControllerKind::kJoint, params, chain,
                                     Eigen::Isometry3d::Identity(), kGravity_W, kDt);
  const RobotState state = AtRest(kQ);
  controller.Start(state, Guess(kGuess_W));
  // The monitor's clock adds one period a cycle: the cycle at which it reaches time_s.
  int verdict_cycle = 0;
  for (double still_s = 0; still_s < params.give_up.time_s; still_s += kDt) ++verdict_cycle;
  ASSERT_GE(verdict_cycle, 200);
  ASSERT_LE(verdict_cycle, 201);
  RobotCommand command;
  for (int cycle = 1; cycle < verdict_cycle; ++cycle) {
    controller.Update(state, &command);
    ASSERT_EQ(controller.telemetry().verdict, StallVerdict::kWorking) << cycle;
  }
  const double f_before = controller.telemetry().f_hat_WE.norm();
  EXPECT_GT(f_before, 1.9);  // at the limit: s <= 0.1
  EXPECT_LT(f_before, 2.0);  // and never beyond it
  EXPECT_LE(controller.telemetry().exploration_scale, 0.1);
  controller.Update(state, &command);
  EXPECT_EQ(controller.telemetry().verdict, StallVerdict::kBlocked);
  controller.Update(state, &command);
  EXPECT_EQ(controller.telemetry().verdict, StallVerdict::kBlocked);
}

// The same push without the force limit reached (the default 30 N takes 1.5 s to build up):
// after 0.2 s still, the robot keeps working; it gives up on pushing only.
TEST(JointLawTest, ABlockedArmBelowTheForceLimitKeepsWorking) {
  const geometry::KinematicChain chain = PlanarArm();
  SetpointRobotController controller(ControllerKind::kJoint, Params(), chain,
                                     Eigen::Isometry3d::Identity(), kGravity_W, kDt);
  const RobotState state = AtRest(kQ);
  controller.Start(state, Guess(kGuess_W));
  RobotCommand command;
  for (int cycle = 0; cycle < 300; ++cycle) controller.Update(state, &command);
  EXPECT_EQ(controller.telemetry().verdict, StallVerdict::kWorking);
  EXPECT_NEAR(controller.telemetry().f_hat_WE.norm(), kKappa * 0.299, 5e-3);  // 299 steps of it (lambda takes ~0.03%)
}

// The whole robot-side cycle (model, estimator, set-point law with its posture term and start-up
// search, stall monitor) allocates nothing, for both laws, moving or not: on the planar arm and on
// the shipped LWR's seven joints (read by geometry/ alone), where the posture term has a null
// space to work in.
TEST(SetpointRobotControllerTest, TheControlCycleDoesNotAllocate) {
  const geometry::KinematicChain planar = PlanarArm();
  const geometry::KinematicChain lwr = geometry::KinematicChain::FromUrdfFile(
      std::string(AJAR_SOURCE_DIR) + "/worlds/robots/lwr4.urdf", "lwr_base", "lwr_ee");
  VectorJ q_lwr(7), qdot_lwr(7);
  q_lwr << 0.1, 0.6, -0.2, 1.1, 0.3, -0.5, 0.2;
  qdot_lwr << 0.01, -0.02, 0.03, 0.01, 0.0, 0.02, -0.01;
  for (const auto& [chain, q, qdot] : {std::tuple{&planar, kQ, Q2(0.01, -0.02)},
                                       std::tuple{&lwr, q_lwr, qdot_lwr}}) {
    for (const ControllerKind kind : {ControllerKind::kJoint, ControllerKind::kFollow}) {
      SCOPED_TRACE(std::string(ToString(kind)) + " on " + std::to_string(chain->num_joints()) + " joints");
      ControllerParams params = Params();
      params.null_space.gain_per_s = 0.5;
      params.startup_search = {.enabled = true, .stall_time_s = 0.05, .stall_scale = 0.1,
                               .cone_rate_rad_per_s = 0.5, .max_cone_rad = 2.5,
                               .azimuth_rate_rad_per_s = 1.5, .handover_travel_m = 0.02};
      SetpointRobotController controller(kind, params, *chain, Eigen::Isometry3d::Identity(), kGravity_W, kDt);
      RobotState state = AtRest(q);
      controller.Start(state, Guess(kGuess_W));
      RobotCommand command;
      command.q_d_rad.resize(q.size());
      state.qdot = qdot;
      test_support::AllocationCounter counter;
      for (int cycle = 0; cycle < 200; ++cycle) {
        state.time_s += kDt;
        state.q += kDt * state.qdot;
        controller.Update(state, &command);
      }
      EXPECT_EQ(counter.Stop(), 0);
      EXPECT_TRUE(command.q_d_rad.allFinite());
      EXPECT_GT(controller.telemetry().exploration_scale, 0);
    }
  }
}

// joint.measured_torque: the force the law sees comes from the joint torque sensors less the
// model's gravity. At kQ (link 1 along y, link 2 along x) J_p = [[-1, 0], [1, 1]] (rows x, y)
// and g(q) = |g| (0.5, 0.5). Sensors reading g(q) + J_p^T (3, 4) = g(q) + (1, 4) mean the hand
// pushes (3, 4, 0) N though the set-point is not deflected at all; the damped inverse
// (lambda = 0.01) moves that by about lambda^2 / sigma_min^2 of it, under 5 mN.
TEST(JointLawTest, MeasuredTorqueGivesTheTransmittedForce) {
  const geometry::KinematicChain chain = PlanarArm();
  ControllerParams params = Params();
  params.joint.measured_torque = true;
  SetpointRobotController controller(ControllerKind::kJoint, params, chain,
                                     Eigen::Isometry3d::Identity(), kGravity_W, kDt);
  RobotState state = AtRest(kQ);
  state.has_joint_torque = true;
  state.tau_J_Nm = Q2(0.5 * test_support::kPlanarG + 1, 0.5 * test_support::kPlanarG + 4);
  controller.Start(state, Guess(kGuess_W));
  RobotCommand command;
  controller.Update(state, &command);
  EXPECT_NEAR(controller.telemetry().f_hat_WE.x(), 3.0, 5e-3);
  EXPECT_NEAR(controller.telemetry().f_hat_WE.y(), 4.0, 5e-3);
  EXPECT_NEAR(controller.telemetry().f_hat_WE.z(), 0.0, 1e-12);
  // Without the option the same sensors are ignored: no deflection, no force.
  SetpointRobotController paper(ControllerKind::kJoint, Params(), chain,
                                Eigen::Isometry3d::Identity(), kGravity_W, kDt);
  paper.Start(state, Guess(kGuess_W));
  paper.Update(state, &command);
  EXPECT_EQ(paper.telemetry().f_hat_WE, Eigen::Vector3d::Zero());
}

// A robot without joint torque sensors cannot run the option: Start() says so.
TEST(JointLawTest, MeasuredTorqueNeedsJointTorqueSensors) {
  const geometry::KinematicChain chain = PlanarArm();
  ControllerParams params = Params();
  params.joint.measured_torque = true;
  SetpointRobotController controller(ControllerKind::kJoint, params, chain,
                                     Eigen::Isometry3d::Identity(), kGravity_W, kDt);
  try {
    controller.Start(AtRest(kQ), Guess(kGuess_W));
    FAIL() << "Start() accepted a robot without joint torque sensors";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "joint.measured_torque: the robot has no joint torque sensors");
  }
}

}  // namespace
}  // namespace ajar::robot
