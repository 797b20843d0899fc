// The mobile manipulator's controller on the shipped UR5 world: its real-time contract, its map,
// its start. (The robot in Bullet scenes: tests/physics/mobile_arm_test.cpp.)
#include <gtest/gtest.h>

#include <cmath>

#include "ajar/config/world_file.h"
#include "ajar/robot/mobile_robot_controller.h"
#include "ajar/robot/robot_model.h"
#include "ajar/sim/world_model.h"
#include "allocation_counter.h"
#include "test_worlds.h"

namespace ajar::robot {

using config::LoadWorldFile;
using config::WorldSpec;
using sim::BuildCollisionWorld;
using controller::VectorJ;

namespace {

class MobileRobotTest : public ::testing::Test {
 protected:
  MobileRobotTest()
      : world_(LoadWorldFile(sim::testing::MobileWorldPath())),
        chain_(LoadRobotChain(world_.robot)),
        platform_(LoadRobotPlatform(world_.robot)),
        sensor_(LoadWristSensor(world_.robot, chain_)) {}

  VectorJ ReadyPosture() const {
    VectorJ q(6);
    for (int i = 0; i < 6; ++i) q[i] = world_.robot.seed_posture_rad[i];
    return q;
  }

  WorldSpec world_;
  geometry::KinematicChain chain_;
  geometry::PlatformModel platform_;
  geometry::Payload sensor_;
};

// The whole robot-side cycle (model, estimator, eqs. (4)-(5), admittance, zone distances, the
// platform's distances to the map, base law, compensation) allocates nothing while the arm keeps
// out of the critical zone. The platform stands 8 cm from the drawer's cabinet: the obstacle
// field is active.
TEST_F(MobileRobotTest, ControlCycleDoesNotAllocate) {
  const geometry::CollisionWorld map = BuildCollisionWorld(world_);
  MobileRobotController controller(world_.params, chain_, platform_, *world_.robot.mobile_base,
                                   sensor_, world_.gravity_W, world_.time_step_s, &map);
  RobotState state;
  state.q = ReadyPosture();
  state.qdot = VectorJ::Constant(6, 0.01);
  state.has_wrench = true;
  state.f_S = Eigen::Vector3d(1, 2, 3);
  state.has_base = true;
  state.base_pose_W = Eigen::Vector3d(0.40, -0.60, 0.0);
  TaskHint hint;
  hint.initial_direction_W = Eigen::Vector3d(-1, 0, 0);
  controller.Start(state, hint);
  RobotCommand command;
  command.qdot_rad_per_s.resize(6);
  test_support::AllocationCounter counter;
  for (int cycle = 0; cycle < 200; ++cycle) {
    state.time_s += 0.001;
    state.q += 0.001 * state.qdot;
    controller.Update(state, &command);
  }
  EXPECT_EQ(counter.Stop(), 0);
  EXPECT_TRUE(command.qdot_rad_per_s.allFinite());
  EXPECT_TRUE(command.base_velocity_W.allFinite());
  EXPECT_GT(controller.telemetry().min_zone_distance_m, 0.0);  // the allocation-free case
  EXPECT_GT(controller.telemetry().f_hat_WE.norm(), 0.0);      // it explored
  EXPECT_GE(controller.telemetry().active_obstacles, 1);
  EXPECT_LT(controller.telemetry().min_obstacle_distance_m, 0.15);
}

TEST_F(MobileRobotTest, TheObstacleFieldNeedsAMap) {
  EXPECT_THROW(MobileRobotController(world_.params, chain_, platform_, *world_.robot.mobile_base,
                                     sensor_, world_.gravity_W, world_.time_step_s),
               ConfigError);
}

// At the start nothing moves: the controller commands no motion until the set-point has left the
// hand (the admittance frame starts on it, and so does p_d).
TEST_F(MobileRobotTest, StartsAtRestOnTheHand) {
  const geometry::CollisionWorld map = BuildCollisionWorld(world_);
  MobileRobotController controller(world_.params, chain_, platform_, *world_.robot.mobile_base,
                                   sensor_, world_.gravity_W, world_.time_step_s, &map);
  RobotState state;
  state.q = ReadyPosture();
  state.qdot = VectorJ::Zero(6);
  state.has_wrench = true;
  state.has_base = true;
  state.base_pose_W = Eigen::Vector3d(-0.1, -0.35, 0.0);
  // The sensor holds the hand's weight: that is the tool load, no force on the environment.
  geometry::KinematicsData data(chain_);
  geometry::ForwardKinematics(chain_, world_.robot.X_WB, state.q, &data);
  const Eigen::Isometry3d X_WS = data.X_WL[sensor_.link_index] * sensor_.X_LS;
  const Eigen::Vector3d load_W = -sensor_.inertial_S.mass_kg * world_.gravity_W;
  state.f_S = X_WS.linear().transpose() * load_W;
  state.m_S = X_WS.linear().transpose() *
              (X_WS.linear() * sensor_.inertial_S.p_LC).cross(load_W);
  TaskHint hint;
  hint.initial_direction_W = Eigen::Vector3d(-1, 0, 0);
  controller.Start(state, hint);
  RobotCommand command;
  controller.Update(state, &command);
  EXPECT_EQ(controller.telemetry().f_hat_WE, Eigen::Vector3d::Zero());
  // The second cycle sees p_d one exploration step nu_d dt ahead of the still hand, along the
  // guess: f_hat = K_p nu_d dt. The hand is commanded no faster than p_d moves.
  controller.Update(state, &command);
  const double nu_d = world_.params.mobile->cartesian.nu_d_m_per_s;
  const double K_p = world_.params.mobile->admittance.stiffness_N_per_m;
  const Eigen::Vector3d f_expected = K_p * nu_d * world_.time_step_s * hint.initial_direction_W;
  EXPECT_LT((controller.telemetry().f_hat_WE - f_expected).norm(), 1e-9)
      << controller.telemetry().f_hat_WE.transpose();
  controller::Jacobian6 J(6, 6);
  geometry::EndEffectorJacobian(chain_, data, &J);
  const Eigen::Vector3d v_WE = J.topRows<3>() * command.qdot_rad_per_s;
  EXPECT_LT(v_WE.norm(), nu_d) << v_WE.transpose();
}

}  // namespace
}  // namespace ajar::robot
