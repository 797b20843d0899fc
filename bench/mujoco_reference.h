#pragma once
// A peer of physics::ReferenceArmAndDoor in MuJoCo: the same arm holding the same door (the
// chain's links, joints, limits, inertias and collision shapes, the door's hinge, body and
// handle, the grasp at the hand's tool point, contacts between the arm's links and the door),
// with MuJoCo's defaults. bench/perf_table.py prints ajar's figures as ratios of its step too.
// Optional: built only where libmujoco-dev is installed, and nothing of ajar depends on it.
#include <Eigen/Geometry>
#include <memory>
#include <string>

#include "ajar/config/world_spec.h"
#include "ajar/controller/types.h"
#include "ajar/geometry/kinematic_chain.h"

namespace ajar::bench {

// The scene as MJCF: the arm's base at X_WB, its bodies in the chain's link frames (so q = 0 is
// the chain's zero), the door closed, the grasp a `connect` equality from the hand's tool point.
// Throws std::invalid_argument for a joint other than revolute or prismatic, or a mesh collision
// shape (primitives only).
std::string MujocoArmAndDoorXml(const geometry::KinematicChain& chain,
                                const Eigen::Isometry3d& X_WB, const config::MechanismSpec& door,
                                const Eigen::Vector3d& gravity_W, double time_step_s);

class MujocoArmAndDoor {
 public:
  // The arm at q0 with its hand on the handle of `door`, as ReferenceArmAndDoor's constructor.
  // Throws std::runtime_error with MuJoCo's message if the model does not load.
  MujocoArmAndDoor(const geometry::KinematicChain& chain, const Eigen::Isometry3d& X_WB,
                   const controller::VectorJ& q0, const config::MechanismSpec& door,
                   const Eigen::Vector3d& gravity_W, double time_step_s);
  ~MujocoArmAndDoor();
  MujocoArmAndDoor(const MujocoArmAndDoor&) = delete;
  MujocoArmAndDoor& operator=(const MujocoArmAndDoor&) = delete;

  // Joint torques for the next step, N m (held until set again, as MuJoCo's qfrc_applied is).
  void SetArmTorques(const controller::VectorJ& tau_Nm);
  // One mj_step.
  void Step();
  double door_angle_rad() const;
  controller::VectorJ arm_q() const;
  // How far the hand's tool point is from the handle point it holds, m.
  double grasp_error_m() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ajar::bench
