// The robot's body below its controller (sim/episode/src/simulated_robot.h): each command mode
// reaches the motors through the robot's own low-level layer, the motors deliver no more than
// their limits, and the world steps once per Step().
#include "simulated_robot.h"

#include <gtest/gtest.h>

#include "ajar/config/world_file.h"
#include "ajar/geometry/kinematic_chain.h"
#include "ajar/physics/bullet_world.h"
#include "ajar/robot/robot_model.h"
#include "test_worlds.h"

namespace ajar::sim {
namespace {

using controller::VectorJ;
using robot::CommandMode;
using robot::RobotCommand;

// The default world's LWR alone in Bullet, in a posture away from its limits, at rest.
struct LwrAlone {
  explicit LwrAlone(double torque_limit_scale = 1.0)
      : world(WithTorqueScale(config::LoadWorldFile(testing::DefaultWorldPath()),
                              torque_limit_scale)),
        chain(robot::LoadRobotChain(world.robot)),
        sim(world.gravity_W, world.time_step_s),
        robot(&sim, world, world.robot, chain, nullptr) {
    q0 = VectorJ(7);
    q0 << 0.1, 0.6, -0.2, 1.1, 0.3, -0.5, 0.2;
    sim.AddArm(chain, world.robot.X_WB, q0);
  }
  static config::WorldSpec WithTorqueScale(config::WorldSpec w, double scale) {
    w.params.faults.torque_limit_scale = scale;
    return w;
  }
  // One Step() under `command` on the true encoders; the joints after it.
  physics::ArmReading StepWith(const RobotCommand& command) {
    const physics::ArmReading now = sim.ReadArm();
    robot.Step(command, now.q, now.qdot, robot.X_WB());
    return sim.ReadArm();
  }

  config::WorldSpec world;
  geometry::KinematicChain chain;
  physics::BulletWorld sim;
  SimulatedRobot robot;
  VectorJ q0;
};

RobotCommand Torques(const VectorJ& tau_Nm) {
  RobotCommand command;
  command.mode = CommandMode::kJointTorque;
  command.tau_Nm = tau_Nm;
  return command;
}

// At rest with q_d = q the joint impedance commands gravity compensation alone, g(q): the same
// step as a torque command of g(q).
TEST(SimulatedRobotTest, ASetPointAtTheArmIsGravityCompensationThroughTheImpedanceLayer) {
  LwrAlone by_setpoint, by_torque;
  RobotCommand setpoint;
  setpoint.mode = CommandMode::kJointSetpoint;
  setpoint.q_d_rad = by_setpoint.q0;
  geometry::KinematicsData data(by_torque.chain);
  geometry::ForwardKinematics(by_torque.chain, by_torque.world.robot.X_WB, by_torque.q0, &data);
  VectorJ g(7);
  geometry::GravityTorques(by_torque.chain, data, by_torque.world.gravity_W, &g);
  const physics::ArmReading a = by_setpoint.StepWith(setpoint);
  const physics::ArmReading b = by_torque.StepWith(Torques(g));
  EXPECT_EQ(a.q, b.q);
  EXPECT_EQ(a.qdot, b.qdot);
  // Held against gravity: after one step the joints are nearly at rest; without the torques the
  // arm starts to fall.
  LwrAlone unheld;
  const double falling_rad_per_s =
      unheld.StepWith(Torques(VectorJ::Zero(7))).qdot.cwiseAbs().maxCoeff();
  EXPECT_LT(a.qdot.cwiseAbs().maxCoeff(), 1e-3 * falling_rad_per_s) << a.qdot.transpose();
}

// A torque beyond what the motors deliver (here half of the model's effort limits) moves the arm
// exactly as the limit itself does, in either direction.
TEST(SimulatedRobotTest, TheMotorsDeliverAtMostTheirLimit) {
  for (const double sign : {1.0, -1.0}) {
    LwrAlone beyond(0.5), at_limit(0.5);
    const VectorJ limit_Nm = 0.5 * at_limit.chain.effort_limits();
    const physics::ArmReading a = beyond.StepWith(Torques(sign * 10.0 * limit_Nm));
    const physics::ArmReading b = at_limit.StepWith(Torques(sign * limit_Nm));
    EXPECT_EQ(a.q, b.q) << sign;
    EXPECT_EQ(a.qdot, b.qdot) << sign;
    // And not as the full limit does: the clamp is at the scaled one.
    LwrAlone full(1.0);
    const physics::ArmReading c = full.StepWith(Torques(sign * at_limit.chain.effort_limits()));
    EXPECT_NE(a.qdot, c.qdot) << sign;
  }
}

// Each Step() is one physics step of the world's time step.
TEST(SimulatedRobotTest, EachStepIsOnePhysicsStep) {
  LwrAlone lwr;
  EXPECT_EQ(lwr.robot.steps(), 0);
  EXPECT_EQ(lwr.robot.servo(), nullptr);  // a torque-controlled arm has no servo
  EXPECT_FALSE(lwr.robot.has_platform());
  EXPECT_TRUE(lwr.robot.X_WB().isApprox(lwr.world.robot.X_WB));
  for (int k = 1; k <= 3; ++k) {
    lwr.StepWith(Torques(VectorJ::Zero(7)));
    EXPECT_EQ(lwr.robot.steps(), k);
    EXPECT_DOUBLE_EQ(lwr.sim.time_s(), k * lwr.world.time_step_s);
  }
}

}  // namespace
}  // namespace ajar::sim
