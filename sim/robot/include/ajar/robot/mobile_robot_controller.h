#pragma once
// The paper's controller on the admittance-controlled mobile manipulator (Sec. 2.3 and 3.1), one
// control cycle:
//   encoders q, qdot; odometry (x, y, yaw); wrist F/T  ->  model: X_WB = X_WP X_PA, X_WE(q), J(q)
//   -> estimator (Sec. 2.1) on the hand's velocity in W: J_p qdot plus the platform's share
//   -> set-point law, eqs. (4)-(5) in Cartesian form: p_d moves along the estimate at nu_d while
//      p_d - p is kept parallel to it; the force limit scales nu_d by K_p |p_d - p|
//   -> admittance, eq. (3): the measured hand force (tool load removed) drives the compliant frame
//      C about p_d; rotation with zero stiffness (a damped force-follow)
//   -> base law (Sec. 2.3): the critical zone's repelling field (FCL distances, highest priority)
//      plus the ascent of eq. (9)'s local gradient, within the platform's limits
//   -> eq. (8): the arm's twist is C's (plus a position-error correction) minus the platform's
//      share, so the platform's motion does not move the hand; qdot = J^# twist to the joint servo,
//      plus the posture term of the joint laws (null_space_posture.h) in the null space of hand
//      translation: the free orientation of a caging grasp turns the wrist towards mid-range.
// It uses only the robot's own model (geometry/) and the laws (controller/): no simulator.
#include <array>
#include <optional>

#include "ajar/controller/admittance.h"
#include "ajar/controller/cartesian_setpoint.h"
#include "ajar/controller/constraint_estimator.h"
#include "ajar/controller/direction_search.h"
#include "ajar/controller/mobile_base.h"
#include "ajar/controller/null_space_posture.h"
#include "ajar/controller/stall_monitor.h"
#include "ajar/geometry/base_zone.h"
#include "ajar/geometry/collision_world.h"
#include "ajar/geometry/kinematic_chain.h"
#include "ajar/geometry/platform.h"
#include "ajar/geometry/platform_clearance.h"
#include "ajar/robot/controller_params.h"
#include "ajar/robot/robot_controller.h"
#include "ajar/robot/robot_spec.h"

namespace ajar::robot {

class MobileRobotController final : public RobotController {
 public:
  /// `chain`, `platform` must outlive the controller. `sensor`: the wrist sensor's frame and the
  /// hand beyond it (the tool load the controller removes). `world_model`: the robot's map of the
  /// static world, which the base's obstacle field (mobile.base.obstacles) keeps the platform
  /// from; nullptr, or the field off: the base avoids nothing. The laws' parameters are made
  /// from `params` and the robot's by law_params.h. Throws ConfigError when `params` has no
  /// mobile section or one the laws reject (ValidateMobileParams at the control period, the base
  /// law with the robot's limits), or the obstacle field is on and there is no map.
  MobileRobotController(const ControllerParams& params, const geometry::KinematicChain& chain,
                        const geometry::PlatformModel& platform, const MobileBaseSpec& base,
                        const geometry::Payload& sensor, const Eigen::Vector3d& gravity_W,
                        double control_period_s,
                        const geometry::CollisionWorld* world_model = nullptr);

  void Start(const RobotState& state, const TaskHint& hint) override;
  void Update(const RobotState& state, RobotCommand* command) noexcept override;
  const ControllerTelemetry& telemetry() const override { return telemetry_; }

 private:
  // The steps of Update(), in its order (each the cycle's, with the model at the measured state).
  /// The hand force f_WH and moment m_WH (about E) in W from the wrist sensor.
  void HandWrench(const RobotState& state, const Eigen::Vector3d& p_WE, Eigen::Vector3d* f_WH,
                  Eigen::Vector3d* m_WH) const;
  /// Eqs. (4)-(5) move p_d along explore_W (dp_W = p_d - p before the move), eq. (3) moves C;
  /// C is held within tracking.max_error_m of the hand. Returns whether it had to be (lagging).
  bool MoveCompliantFrame(const RobotState& state, const Eigen::Vector3d& p_WE,
                          const Eigen::Vector3d& dp_W, const Eigen::Vector3d& explore_W) noexcept;
  /// Sec. 2.3: the base command b_dot_W_ (zero with the base off), and its telemetry. J_pinv:
  /// J_'s damped pseudo-inverse, factored once a cycle for the base law and the arm's command.
  void StepBase(const RobotState& state, const Eigen::Isometry3d& X_WP, const Eigen::Vector3d& p_WE,
                const controller::DampedPseudoInverse6& J_pinv) noexcept;
  /// Eq. (8) and the posture term: the arm's joint velocities and the base's command.
  void CommandArm(const RobotState& state, const Eigen::Vector3d& p_WE,
                  const controller::BaseJacobian& J_bE,
                  const controller::DampedPseudoInverse6& J_pinv,
                  RobotCommand* command) const noexcept;

  MobileControllerParams mobile_;
  controller::CartesianSetpointParams cartesian_;  // mobile.cartesian's law
  double pinv_damping_;
  controller::NullSpacePostureParams null_space_;
  controller::VectorJ unit_stiffness_;
  const geometry::KinematicChain& chain_;
  const geometry::PlatformModel& platform_;
  geometry::Payload sensor_;
  Eigen::Vector3d gravity_W_;
  double dt_;
  controller::JointLimits limits_;
  controller::VectorJ qdot_limit_;
  controller::ConstraintEstimator estimator_;
  controller::DirectionSearch search_;
  controller::StallMonitor give_up_;
  double limit_margin_rad_;
  controller::CartesianAdmittance admittance_;
  controller::BaseLawParams base_law_;
  geometry::BaseZone zone_;
  std::optional<geometry::PlatformClearance> obstacles_;  // with the obstacle field on
  // Workspaces, allocated once.
  geometry::KinematicsData data_;
  controller::Jacobian6 J_;
  controller::Jacobian6 J_point_;
  std::array<geometry::ZoneDistance, controller::kMaxZoneLinks> zone_distances_;
  std::array<geometry::PlatformObstacle, controller::kMaxObstacles> obstacle_distances_;
  controller::BaseLawInput base_input_;
  Eigen::Vector3d p_d_W_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_WE_start_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d b_dot_W_ = Eigen::Vector3d::Zero();  // the last base command
  double exploration_scale_ = 1;
  Eigen::Vector3d f_hat_W_ = Eigen::Vector3d::Zero();  // the force the limit acts on (N, in W)
  ControllerTelemetry telemetry_;
};

}  // namespace ajar::robot
