#pragma once
// The narrow interface between the simulated robot and whatever controls it. Each cycle the
// controller gets what a real arm's encoders give (time, q, qdot) and returns joint torques. It
// never sees the mechanism, its type, the handle force or any other ground truth.
//
// Real-time contract of Update(): called once per control period (1 ms); it must not allocate,
// block or throw, and must return finite torques. Start() may allocate.
#include <Eigen/Core>

#include "ajar/controller/types.h"

namespace ajar::sim {

using controller::VectorJ;

struct RobotState {
  double time_s = 0;
  VectorJ q;     ///< measured joint positions, rad (n x 1)
  VectorJ qdot;  ///< measured joint velocities, rad/s (n x 1)
};

/// What a user or a perception system tells the robot about the task: only a first guess.
struct TaskHint {
  Eigen::Vector3d initial_direction_W = Eigen::Vector3d::UnitX();  ///< unit pull direction
};

/// The controller's internal state, for traces and metrics (never fed back into the world).
struct ControllerTelemetry {
  VectorJ q_d;                                          ///< virtual joint set-point, rad
  Eigen::Vector3d d_hat_W = Eigen::Vector3d::UnitX();  ///< constraint estimate
  bool estimate_valid = false;
  Eigen::Vector3d explore_W = Eigen::Vector3d::UnitX();  ///< direction the set-point explores along
  bool searching = false;  ///< the start-up direction search is sweeping
  Eigen::Vector3d f_hat_WE = Eigen::Vector3d::Zero();  ///< force the controller believes it applies
  double exploration_scale = 0;
  int saturated_joints = 0;
};

class RobotController {
 public:
  virtual ~RobotController() = default;
  virtual void Start(const RobotState& state, const TaskHint& hint) = 0;
  virtual void Update(const RobotState& state, VectorJ* tau_Nm) noexcept = 0;
  virtual const ControllerTelemetry& telemetry() const = 0;
};

}  // namespace ajar::sim
