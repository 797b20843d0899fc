// The built-in controllers as factories (sim/robot/src/builtin_controllers.cpp): their names and
// force limits as the trace header and the results give them, the law a robot runs by default,
// and what make() says when a law does not fit the robot it is asked to drive.
#include "ajar/robot/builtin_controllers.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <utility>

#include "ajar/controller/config_error.h"
#include "planar_arm.h"

namespace ajar::robot {
namespace {

using controller::VectorJ;
using test_support::PlanarArm;
using test_support::Q2;

// The two set-point laws share one force limit; the mobile manipulator has its own.
ControllerParams Params() {
  ControllerParams p;
  p.pinv_damping = 0.01;
  p.setpoint_limit_margin_rad = 0.05;
  p.estimator.window_size = 10;
  p.estimator.deadband_m_per_s = 0.003;
  p.impedance.stiffness_Nm_per_rad = 100;
  p.impedance.damping_ratio = 0.7;
  p.force_limit.limit_N = 42.5;
  p.force_limit.band_N = 5;
  p.null_space.max_speed_rad_per_s = 0.5;
  p.startup_search.stall_scale = 0.1;
  p.give_up.time_s = 0.5;
  p.give_up.travel_m = 0.002;
  p.joint.kappa_d_N_per_s = 20;
  p.joint.k_cor_per_s = 5;
  p.follow.nu_d_m_per_s = 0.05;
  p.follow.k_cor_per_s = 5;
  return p;
}

// What the planar arm tells a controller: no wrist sensor, no platform, no map.
ControllerContext Context(const geometry::KinematicChain& chain, Actuation actuation) {
  return ControllerContext{chain,
                           actuation,
                           chain.limits(),
                           chain.velocity_limits(),
                           chain.effort_limits(),
                           /*control_period_s=*/0.001,
                           Eigen::Isometry3d::Identity(),
                           test_support::PlanarGravity_W(),
                           /*wrist_sensor=*/nullptr,
                           /*platform=*/nullptr,
                           /*mobile_base=*/nullptr,
                           TaskHint{},
                           /*world_model=*/nullptr};
}

// Expects make() to throw ConfigError with exactly `message`.
void ExpectMakeError(const ControllerFactory& factory, const ControllerContext& context,
                     const std::string& message) {
  try {
    factory.make(context);
    ADD_FAILURE() << factory.name << ": expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), message) << factory.name;
  }
}

TEST(BuiltinControllerTest, NamesAndForceLimitsAreTheLawsAndTheParameterFiles) {
  ControllerParams params = Params();
  const ControllerFactory joint = BuiltinController(ControllerKind::kJoint, params);
  const ControllerFactory follow = BuiltinController(ControllerKind::kFollow, params);
  EXPECT_EQ(joint.name, "joint");
  EXPECT_EQ(follow.name, "follow");
  EXPECT_EQ(joint.force_limit_N, 42.5);
  EXPECT_EQ(follow.force_limit_N, 42.5);
  EXPECT_TRUE(joint.make);
  // The mobile manipulator's law states its own limit, and none without the mobile section.
  EXPECT_EQ(BuiltinController(ControllerKind::kCartesian, params).name, "cartesian");
  EXPECT_EQ(BuiltinController(ControllerKind::kCartesian, params).force_limit_N, std::nullopt);
  params.mobile = MobileControllerParams{};
  params.mobile->force_limit.limit_N = 25;
  EXPECT_EQ(BuiltinController(ControllerKind::kCartesian, params).force_limit_N, 25.0);
}

TEST(BuiltinControllerTest, KindsAndTheirNamesGoBothWays) {
  for (const ControllerKind kind : {ControllerKind::kJoint, ControllerKind::kFollow, ControllerKind::kCartesian})
    EXPECT_EQ(ControllerKindFromString(ToString(kind)), kind) << ToString(kind);
  EXPECT_EQ(ControllerKindFromString("Joint"), std::nullopt);
  EXPECT_EQ(ControllerKindFromString(""), std::nullopt);
}

TEST(BuiltinControllerTest, ATorqueArmRunsTheJointLawAVelocityArmTheCartesianOne) {
  RobotSpec robot;
  robot.actuation = Actuation::kTorque;
  EXPECT_EQ(DefaultController(robot), ControllerKind::kJoint);
  robot.actuation = Actuation::kVelocity;
  EXPECT_EQ(DefaultController(robot), ControllerKind::kCartesian);
}

// Both set-point laws on a torque arm: a controller with the factory's parameters. At the
// planar arm's test posture (J_p = [-1, 0; 1, 1; 0, 0]) pulling along x (the default hint), the
// joint law's first step is dt K^-1 J_p^T kappa_d e_x = dt (20 / 100) (-1, 0); the baseline's
// dt (J^T J + lambda^2 I)^-1 J_p^T nu_d e_x with J^T J = [3, 2; 2, 2] (setpoint_robot_controller_test.cpp).
TEST(BuiltinControllerTest, TheSetpointLawsMakeAControllerForATorqueArmWithTheirParameters) {
  const geometry::KinematicChain chain = PlanarArm();
  Eigen::Matrix2d JtJ;
  JtJ << 3, 2, 2, 2;
  const Eigen::Vector2d u_follow =
      (JtJ + 1e-4 * Eigen::Matrix2d::Identity()).inverse() * Eigen::Vector2d(-0.05, 0);
  for (const auto& [kind, u] : {std::pair{ControllerKind::kJoint, Eigen::Vector2d(-0.2, 0)},
                                std::pair{ControllerKind::kFollow, u_follow}}) {
    const std::unique_ptr<RobotController> controller =
        BuiltinController(kind, Params()).make(Context(chain, Actuation::kTorque));
    ASSERT_NE(controller, nullptr) << ToString(kind);
    RobotState state;
    state.q = Q2(M_PI / 2, -M_PI / 2);
    state.qdot = VectorJ::Zero(2);
    controller->Start(state, TaskHint{});
    RobotCommand command;
    controller->Update(state, &command);
    EXPECT_EQ(command.mode, CommandMode::kJointSetpoint) << ToString(kind);
    EXPECT_LT((command.q_d_rad - (state.q + 0.001 * u)).norm(), 1e-14)
        << ToString(kind) << ": " << command.q_d_rad.transpose();
  }
}

TEST(BuiltinControllerTest, ALawTheRobotCannotRunIsAConfigErrorSayingWhatItNeeds) {
  const geometry::KinematicChain chain = PlanarArm();
  // A joint law on a velocity-controlled arm.
  for (const ControllerKind kind : {ControllerKind::kJoint, ControllerKind::kFollow})
    ExpectMakeError(BuiltinController(kind, Params()), Context(chain, Actuation::kVelocity),
                    std::string("controller '") + ToString(kind) + "' needs a torque-controlled robot");
  // The Cartesian law on an arm without a platform and a wrist sensor, torque or velocity.
  ControllerParams params = Params();
  params.mobile = MobileControllerParams{};
  for (const Actuation actuation : {Actuation::kTorque, Actuation::kVelocity})
    ExpectMakeError(BuiltinController(ControllerKind::kCartesian, params), Context(chain, actuation),
                    "controller 'cartesian' needs a robot on a mobile base with a wrist force/torque "
                    "sensor");
}

}  // namespace
}  // namespace ajar::robot
