// The MuJoCo peer of the raw Bullet step (bench/mujoco_reference.h) is the same scene: the kitchen's
// LWR holding cupboard_left at its grasped start, held up by the gravity torques of that start,
// keeps its grasp and its posture in MuJoCo as it does in Bullet.
#include "mujoco_reference.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "ajar/config/world_file.h"
#include "ajar/physics/reference_scene.h"
#include "ajar/robot/robot_model.h"
#include "test_worlds.h"

namespace ajar::bench {
namespace {

TEST(MujocoArmAndDoorTest, HoldsTheKitchenDoorAsTheBulletSceneDoes) {
  const config::WorldSpec kitchen = config::LoadWorldFile(sim::testing::KitchenWorldPath());
  const geometry::KinematicChain chain = robot::LoadRobotChain(kitchen.robot);
  const config::MechanismSpec& door =
      kitchen.mechanisms.at(static_cast<std::size_t>(*kitchen.FindMechanism("cupboard_left")));
  const auto start = physics::ReferenceStartOn(chain, kitchen.robot, door, kitchen.gravity_W);
  ASSERT_TRUE(start);
  const controller::VectorJ& q0 = start->q_rad;
  const controller::VectorJ& g = start->g_Nm;

  MujocoArmAndDoor mujoco(chain, kitchen.robot.X_WB, q0, door, kitchen.gravity_W,
                          kitchen.time_step_s);
  physics::ReferenceArmAndDoor bullet(chain, kitchen.robot.X_WB, q0, door, kitchen.gravity_W,
                                      kitchen.time_step_s);
  EXPECT_LT(mujoco.grasp_error_m(), 1e-12);  // the grasp starts where the hand is
  EXPECT_EQ(mujoco.door_angle_rad(), 0);
  const auto step_both = [&](const controller::VectorJ& tau_Nm, int steps) {
    double worst_grasp_m = 0;
    for (int k = 0; k < steps; ++k) {
      mujoco.SetArmTorques(tau_Nm);
      mujoco.Step();
      bullet.SetArmTorques(tau_Nm);
      bullet.Step();
      worst_grasp_m = std::max(worst_grasp_m, mujoco.grasp_error_m());
    }
    return worst_grasp_m;
  };

  // Held for 1 s by the torques ajar's model gives for gravity: the masses, centres of mass and
  // frames are MuJoCo's too, or the arm would sag (it moves 2.5e-15 rad, the door 2e-16).
  EXPECT_LT(step_both(g, 1000), 1e-9);
  EXPECT_LT((mujoco.arm_q() - q0).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT(std::abs(mujoco.door_angle_rad()), 1e-9);

  // Then the hand pulls the handle with 10 N along its path for 0.3 s (torques J^T f of the start):
  // the door opens as Bullet's does (0.1136 against 0.1133 rad when written) and the grasp holds.
  geometry::KinematicsData data(chain);
  geometry::ForwardKinematics(chain, kitchen.robot.X_WB, q0, &data);
  geometry::Jacobian6 J(6, chain.num_joints());
  geometry::EndEffectorJacobian(chain, data, &J);
  const Eigen::Vector3d tangent_W = door.axis_W.cross(door.p_WH - door.p_WA).normalized();
  const controller::VectorJ pull = g + J.topRows<3>().transpose() * (10.0 * tangent_W);
  EXPECT_LT(step_both(pull, 300), 1e-3);
  EXPECT_GT(bullet.door_angle_rad(), 0.1);
  EXPECT_NEAR(mujoco.door_angle_rad(), bullet.door_angle_rad(), 0.02 * bullet.door_angle_rad());
}

}  // namespace
}  // namespace ajar::bench
