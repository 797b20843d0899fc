#include "ajar/physics/reference_scene.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ajar/config/world_file.h"
#include "ajar/geometry/kinematic_chain.h"
#include "ajar/robot/robot_model.h"
#include "ajar/robot/start_grasp.h"
#include "test_worlds.h"

namespace ajar::physics {
namespace {

// The yardstick must be a working scene, not a cheap broken one: the arm holding the kitchen's
// left cupboard door at its grasped start, its gravity compensated, keeps the door closed and
// stays put (no contact impulse from the hand on the handle it holds, nothing diverging).
TEST(ReferenceArmAndDoorTest, TheHeldDoorStaysClosedUnderGravityCompensation) {
  const config::WorldSpec kitchen =
      config::LoadWorldFile(sim::testing::SourcePath("worlds/kitchen.yaml"));
  const geometry::KinematicChain chain = robot::LoadRobotChain(kitchen.robot);
  const auto& door =
      kitchen.mechanisms.at(static_cast<std::size_t>(*kitchen.FindMechanism("cupboard_left")));
  const auto start = robot::SolveStartGrasp(chain, kitchen.robot, door.p_WH,
                                            robot::StartGraspSeed(chain, kitchen.robot, door.p_WH));
  ASSERT_TRUE(start.has_value());
  ReferenceArmAndDoor scene(chain, kitchen.robot.X_WB, start->q, door, kitchen.gravity_W,
                            kitchen.time_step_s);
  geometry::KinematicsData data(chain);
  geometry::ForwardKinematics(chain, kitchen.robot.X_WB, start->q, &data);
  controller::VectorJ g(chain.num_joints());
  geometry::GravityTorques(chain, data, kitchen.gravity_W, &g);
  for (int step = 0; step < 2000; ++step) {
    scene.SetArmTorques(g);
    scene.Step();
  }
  EXPECT_TRUE(std::isfinite(scene.door_angle_rad()));
  EXPECT_LT(std::abs(scene.door_angle_rad()), 0.01);
}

}  // namespace
}  // namespace ajar::physics
