#include "ajar/robot/setpoint_robot_controller.h"

#include <gtest/gtest.h>

#include "ajar/config/world_file.h"
#include "ajar/geometry/kinematic_chain.h"
#include "ajar/robot/joint_layers.h"
#include "allocation_counter.h"
#include "test_worlds.h"

namespace ajar::robot {

using config::LoadWorldFile;
using config::WorldSpec;
using controller::VectorJ;
using config::LoadWorldFile;
using config::WorldSpec;

namespace {

class SetpointRobotControllerTest : public ::testing::TestWithParam<ControllerKind> {
 protected:
  SetpointRobotControllerTest()
      : world_(LoadWorldFile(sim::testing::DefaultWorldPath())),
        chain_(geometry::KinematicChain::FromUrdfFile(world_.robot.urdf_path, world_.robot.base_link,
                                                      world_.robot.ee_link)) {}
  WorldSpec world_;
  geometry::KinematicChain chain_;
};

// At rest the first command is the measured posture plus the tiny set-point step of one cycle,
// |q_d - q| <= |u| dt with |u| bounded by kappa_d / K * |J| (~0.5 rad/s), to the robot's
// impedance layer; under it the layer's torque is gravity compensation plus K (q_d - q).
TEST_P(SetpointRobotControllerTest, StartsAtTheMeasuredPosture) {
  SetpointRobotController controller(GetParam(), world_.params, chain_, world_.robot.X_WB,
                                     world_.time_step_s);
  RobotState state;
  state.q.resize(7);
  state.q << 0.1, 0.6, -0.2, 1.1, 0.3, -0.5, 0.2;
  state.qdot = VectorJ::Zero(7);
  TaskHint hint;
  hint.initial_direction_W = Eigen::Vector3d(-1, 0, 0);
  controller.Start(state, hint);
  RobotCommand command;
  controller.Update(state, &command);
  EXPECT_EQ(command.mode, CommandMode::kJointSetpoint);
  const VectorJ step = command.q_d_rad - state.q;
  EXPECT_LT(step.cwiseAbs().maxCoeff(), 1.0 * world_.time_step_s) << step.transpose();
  EXPECT_GT(step.norm(), 0.0);  // it did start exploring
  JointImpedanceLayer layer(chain_, world_.params, world_.gravity_W);
  const VectorJ& tau = layer.Update(state.q, state.qdot, command.q_d_rad, world_.robot.X_WB);
  geometry::KinematicsData data(chain_);
  geometry::ForwardKinematics(chain_, world_.robot.X_WB, state.q, &data);
  VectorJ g(7);
  geometry::GravityTorques(chain_, data, world_.gravity_W, &g);
  const VectorJ expected = g + world_.params.impedance.stiffness_Nm_per_rad * step;
  EXPECT_LT((tau - expected).cwiseAbs().maxCoeff(), 1e-9) << (tau - expected).transpose();
  EXPECT_FALSE(controller.telemetry().estimate_valid);
  EXPECT_EQ(controller.telemetry().d_hat_W, Eigen::Vector3d(-1, 0, 0));
}

// The whole robot-side cycle (model, estimator, set-point law, impedance) allocates nothing.
TEST_P(SetpointRobotControllerTest, ControlCycleDoesNotAllocate) {
  SetpointRobotController controller(GetParam(), world_.params, chain_, world_.robot.X_WB,
                                     world_.time_step_s);
  RobotState state;
  state.q.resize(7);
  state.q << 0.1, 0.6, -0.2, 1.1, 0.3, -0.5, 0.2;
  state.qdot.resize(7);
  state.qdot << 0.01, -0.02, 0.03, 0.01, 0.0, 0.02, -0.01;
  controller.Start(state, TaskHint{});
  RobotCommand command;
  command.q_d_rad.resize(7);
  test_support::AllocationCounter counter;
  for (int cycle = 0; cycle < 200; ++cycle) {
    state.time_s += 0.001;
    state.q += 0.001 * state.qdot;
    controller.Update(state, &command);
  }
  EXPECT_EQ(counter.Stop(), 0);
  EXPECT_TRUE(command.q_d_rad.allFinite());
  EXPECT_GT(controller.telemetry().exploration_scale, 0);  // it really explored
}

INSTANTIATE_TEST_SUITE_P(BothLaws, SetpointRobotControllerTest,
                         ::testing::Values(ControllerKind::kJoint, ControllerKind::kFollow),
                         [](const ::testing::TestParamInfo<ControllerKind>& param_info) {
                           return std::string(ToString(param_info.param));
                         });

}  // namespace
}  // namespace ajar::robot
