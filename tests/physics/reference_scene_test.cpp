#include "ajar/physics/reference_scene.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ajar/config/world_file.h"
#include "ajar/geometry/kinematic_chain.h"
#include "ajar/robot/robot_model.h"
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
  const auto start = ReferenceStartOn(chain, kitchen.robot, door, kitchen.gravity_W);
  ASSERT_TRUE(start.has_value());
  ReferenceArmAndDoor scene(chain, kitchen.robot.X_WB, start->q_rad, door, kitchen.gravity_W,
                            kitchen.time_step_s);
  for (int step = 0; step < 2000; ++step) {
    scene.SetArmTorques(start->g_Nm);
    scene.Step();
  }
  EXPECT_TRUE(std::isfinite(scene.door_angle_rad()));
  EXPECT_LT(std::abs(scene.door_angle_rad()), 0.01);
}

}  // namespace
}  // namespace ajar::physics
