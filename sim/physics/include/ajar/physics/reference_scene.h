#pragma once
// The yardstick for ajar's own step: an arm holding a door built in plain Bullet, the way Bullet's
// Featherstone examples build one (btMultiBody with Bullet's defaults, its joint limits, a
// point-to-point grasp, contacts on), with nothing of BulletWorld's (no compliant stops, no
// sleeping, no wrist sensor). Its step is what an arm-and-door scene costs in Bullet before any
// of ajar's work; bench/perf_table.py prints ajar's figures as ratios of it.
#include <Eigen/Geometry>
#include <memory>
#include <optional>

#include "ajar/config/world_spec.h"
#include "ajar/controller/types.h"
#include "ajar/geometry/kinematic_chain.h"
#include "ajar/robot/robot_spec.h"

namespace ajar::physics {

// Where the yardstick starts: the arm's start grasp on `door` (robot::SolveStartGrasp from
// robot::StartGraspSeed) and the gravity torques there (ajar's model), which each of its steps
// applies to hold the arm. nullopt if the arm has no start grasp on the door.
struct ReferenceStart {
  controller::VectorJ q_rad;
  controller::VectorJ g_Nm;
};
std::optional<ReferenceStart> ReferenceStartOn(const geometry::KinematicChain& chain,
                                               const robot::RobotSpec& robot,
                                               const config::MechanismSpec& door,
                                               const Eigen::Vector3d& gravity_W);

class ReferenceArmAndDoor {
 public:
  // The arm at joint angles q0 with its hand on the handle of `door` (the grasp joins the hand's
  // tool point to the handle where they are), gravity along gravity_W, steps of time_step_s.
  ReferenceArmAndDoor(const geometry::KinematicChain& chain, const Eigen::Isometry3d& X_WB,
                      const controller::VectorJ& q0, const config::MechanismSpec& door,
                      const Eigen::Vector3d& gravity_W, double time_step_s);
  ~ReferenceArmAndDoor();
  ReferenceArmAndDoor(const ReferenceArmAndDoor&) = delete;
  ReferenceArmAndDoor& operator=(const ReferenceArmAndDoor&) = delete;

  // Joint torques for the next step, N m (Bullet clears them after each step).
  void SetArmTorques(const controller::VectorJ& tau_Nm);
  // One stepSimulation of exactly the time step.
  void Step();
  double door_angle_rad() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ajar::physics
