#pragma once
// The narrow interface between the simulated robot and whatever controls it. Each cycle the
// controller gets what a real robot's sensors give (time, q, qdot; the wrist force/torque sensor
// and the base odometry where the robot has them) and returns a typed command for the robot's
// actuators. It never sees the mechanism, its type, the handle force or any other ground truth.
//
// Real-time contract of Update(): called once per control period (1 ms); it must not allocate,
// block or throw, and must return a finite command of the robot's kind. Start() may allocate.
#include <Eigen/Core>

#include "ajar/controller/stall_monitor.h"
#include "ajar/controller/types.h"

namespace ajar::robot {

using controller::VectorJ;

struct RobotState {
  double time_s = 0;
  VectorJ q;     ///< measured joint positions, rad (n x 1)
  VectorJ qdot;  ///< measured joint velocities, rad/s (n x 1)
  /// Wrist force/torque sensor, where the robot has one: the force (N) and torque about the
  /// sensor origin (N m) the robot applies through the sensor to everything beyond it (the hand
  /// and, through the hand, the environment), in the sensor frame S. Holding a hand of mass m
  /// still it reads m |g| upwards; the controller removes that load itself.
  bool has_wrench = false;
  Eigen::Vector3d f_S = Eigen::Vector3d::Zero();
  Eigen::Vector3d m_S = Eigen::Vector3d::Zero();
  /// Base odometry, for a mobile robot: the platform frame P's planar pose (x, y in m, yaw in
  /// rad) and velocity (m/s, m/s, rad/s), both in W.
  bool has_base = false;
  Eigen::Vector3d base_pose_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d base_velocity_W = Eigen::Vector3d::Zero();
  /// Joint torque sensors, where the arm has them (a torque-controlled, LWR-class arm): the torque
  /// each joint transmits, N m (n x 1), over the last step. Less the model's gravity torques it is
  /// the external torque J^T f at rest (the arm's own inertia and damping act on it in motion).
  bool has_joint_torque = false;
  VectorJ tau_J_Nm;
};

/// How a command drives the arm: which field of RobotCommand counts.
enum class CommandMode {
  kJointTorque,    ///< tau_Nm straight to the motors (a torque-controlled arm)
  kJointSetpoint,  ///< q_d_rad to the robot's own joint impedance layer (a torque-controlled arm)
  kJointVelocity,  ///< qdot_rad_per_s to the robot's own joint servo (a velocity-controlled arm)
};

/// What the controller commands. As on a real arm the low-level layer (the LWR's joint
/// impedance, an industrial arm's servo) runs inside the robot, at its rate, on its own encoders:
/// a set-point or velocity command is not delayed by the controller's loop.
struct RobotCommand {
  CommandMode mode = CommandMode::kJointTorque;
  VectorJ tau_Nm;          ///< kJointTorque: joint torques, N m (n x 1)
  VectorJ q_d_rad;         ///< kJointSetpoint: the impedance layer's set-point, rad (n x 1)
  VectorJ qdot_rad_per_s;  ///< kJointVelocity: joint velocity targets, rad/s (n x 1)
  /// Mobile robots: the platform's velocity target in W (m/s, m/s, rad/s).
  Eigen::Vector3d base_velocity_W = Eigen::Vector3d::Zero();
};

/// What a user or a perception system tells the robot about the task: only a first guess.
struct TaskHint {
  Eigen::Vector3d initial_direction_W = Eigen::Vector3d::UnitX();  ///< unit pull direction
};

/// The controller's internal state, for traces and metrics (never fed back into the world).
struct ControllerTelemetry {
  VectorJ q_d;                                          ///< virtual joint set-point, rad
  Eigen::Vector3d p_d_W = Eigen::Vector3d::Zero();      ///< virtual hand set-point (Cartesian laws)
  Eigen::Vector3d d_hat_W = Eigen::Vector3d::UnitX();  ///< constraint estimate
  bool estimate_valid = false;
  Eigen::Vector3d explore_W = Eigen::Vector3d::UnitX();  ///< direction the set-point explores along
  bool searching = false;  ///< the start-up direction search is sweeping
  Eigen::Vector3d f_hat_WE = Eigen::Vector3d::Zero();  ///< force the controller believes it applies
  double exploration_scale = 0;
  /// The robot's own verdict: kBlocked or kAtLimit when it has given up (stall_monitor.h).
  controller::StallVerdict verdict = controller::StallVerdict::kWorking;
  // Mobile robots (Sec. 2.3).
  double quality = 0;              ///< F(q) of eq. (9)
  double min_zone_distance_m = 0;  ///< the arm's smallest distance to the critical zone (belief)
  int zone_active_links = 0;       ///< links inside the repelling field's reach
  /// The platform's smallest distance to the robot's map within the obstacle field's reach
  /// (+infinity beyond it, or with the field off); obstacles inside the reach.
  double min_obstacle_distance_m = 0;
  int active_obstacles = 0;
  Eigen::Vector3d base_command_W = Eigen::Vector3d::Zero();  ///< platform velocity commanded
  Eigen::Vector3d quality_gradient = Eigen::Vector3d::Zero();  ///< grad_b F (1/m, 1/m, 1/rad)
};

class RobotController {
 public:
  virtual ~RobotController() = default;
  virtual void Start(const RobotState& state, const TaskHint& hint) = 0;
  virtual void Update(const RobotState& state, RobotCommand* command) noexcept = 0;
  virtual const ControllerTelemetry& telemetry() const = 0;
  /// Why the last Update() could not compute a command, or nullptr (the default: it always can).
  /// A controller that cannot keep the contract by construction (one run by an interpreter, whose
  /// code may raise: the Python package's trampoline) says so here instead of throwing; the
  /// episode checks it after every Update() and ends `controller-error: <this>` before the command
  /// reaches the robot. The text stays valid until the next Update().
  virtual const char* failure() const noexcept { return nullptr; }
};

}  // namespace ajar::robot
