#include "ajar/robot/mobile_robot_controller.h"

#include <algorithm>

#include "ajar/controller/cartesian_setpoint.h"
#include "ajar/controller/config_error.h"
#include "ajar/controller/force_limit.h"
#include "ajar/controller/joint_limit_quality.h"
#include "ajar/controller/linear_algebra.h"
#include "ajar/controller/null_space_posture.h"
#include "ajar/robot/law_params.h"

namespace ajar::robot {
namespace {

const MobileControllerParams& MobileSection(const ControllerParams& params) {
  if (!params.mobile)
    throw ConfigError(
        "the mobile manipulator's controller needs the parameter file's 'mobile' section");
  return *params.mobile;
}

}  // namespace

MobileRobotController::MobileRobotController(const ControllerParams& params,
                                             const geometry::KinematicChain& chain,
                                             const geometry::PlatformModel& platform,
                                             const MobileBaseSpec& base,
                                             const geometry::Payload& sensor,
                                             const Eigen::Vector3d& gravity_W,
                                             double control_period_s,
                                             const geometry::CollisionWorld* world_model)
    : mobile_(MobileSection(params)),
      cartesian_(MobileCartesianLaw(mobile_, params.pinv_damping)),
      pinv_damping_(params.pinv_damping),
      null_space_(NullSpaceLaw(params)),
      chain_(chain),
      platform_(platform),
      sensor_(sensor),
      gravity_W_(gravity_W),
      dt_(control_period_s),
      limits_(chain.limits()),
      qdot_limit_(chain.velocity_limits()),
      estimator_(params.estimator),
      search_(StartupSearchLaw(params, ControllerKind::kCartesian)),
      give_up_(GiveUpLaw(params)),
      limit_margin_rad_(params.setpoint_limit_margin_rad),
      admittance_(mobile_.admittance),
      base_law_(BaseLaw(mobile_, params.pinv_damping, base, chain.limits())),
      zone_(chain, platform, mobile_.zone),
      data_(chain) {
  ThrowIfInvalid("MobileRobotController",
                 FirstProblem({ValidateMobileParams(mobile_, control_period_s),
                               cartesian_.Validate(), null_space_.Validate(),
                               Within("base", base_law_.Validate())}));
  const int n = chain.num_joints();
  J_.resize(6, n);
  J_point_.resize(6, n);
  unit_stiffness_ = controller::VectorJ::Ones(n);
  for (auto& link : base_input_.links) link.Jp_link.resize(3, n);
  if (base_law_.obstacles.enabled) {
    if (world_model == nullptr)
      throw ConfigError("controller 'cartesian': the base's obstacle field (mobile.base.obstacles) "
                        "needs the robot's map of the world (ControllerContext::world_model)");
    obstacles_.emplace(platform, *world_model);
  }
}

void MobileRobotController::Start(const RobotState& state, const TaskHint& hint) {
  estimator_.Reset(hint.initial_direction_W);
  search_.Reset(hint.initial_direction_W);
  const Eigen::Isometry3d X_WB =
      geometry::PlatformPoseFromPlanar(state.base_pose_W) * platform_.X_PA;
  geometry::ForwardKinematics(chain_, X_WB, state.q, &data_);
  admittance_.Reset(data_.X_WE);
  p_d_W_ = data_.X_WE.translation();  // no offset: no force at the start
  p_WE_start_ = p_d_W_;
  give_up_.Reset(p_WE_start_);
  b_dot_W_.setZero();
  exploration_scale_ = 1;
  f_hat_W_.setZero();
  telemetry_ = ControllerTelemetry{};
  telemetry_.q_d = state.q;
  telemetry_.p_d_W = p_d_W_;
  telemetry_.d_hat_W = hint.initial_direction_W.normalized();
}

void MobileRobotController::Update(const RobotState& state, RobotCommand* command) noexcept {
  const Eigen::Isometry3d X_WP = geometry::PlatformPoseFromPlanar(state.base_pose_W);
  geometry::ForwardKinematics(chain_, X_WP * platform_.X_PA, state.q, &data_);
  geometry::EndEffectorJacobian(chain_, data_, &J_);
  const Eigen::Vector3d p_WE = data_.X_WE.translation();
  const controller::BaseJacobian J_bE = controller::BaseMotionJacobian(p_WE, X_WP.translation());

  // Sec. 2.1 on the hand's velocity in W: the arm's share and the platform's.
  const Eigen::Vector3d v_WE =
      J_.topRows<3>() * state.qdot + J_bE.topRows<3>() * state.base_velocity_W;
  const controller::ConstraintEstimate& estimate = estimator_.Update(v_WE);
  const Eigen::Vector3d& explore_W =
      search_.Update(estimate, exploration_scale_, (p_WE - p_WE_start_).norm(), dt_);

  const Eigen::Vector3d dp_W = p_d_W_ - p_WE;
  const bool lagging = MoveCompliantFrame(state, p_WE, dp_W, explore_W);
  // The base law's damping is the file's pinv_damping too (BaseLaw): one factor serves both.
  const controller::DampedPseudoInverse6 J_pinv(J_, pinv_damping_);
  StepBase(state, X_WP, p_WE, J_pinv);
  CommandArm(state, p_WE, J_bE, J_pinv, command);

  // Pinned: a joint at its limit margin, or the hand unable to follow C.
  const bool pinned = lagging || (state.q - limits_.lower).minCoeff() <= limit_margin_rad_ ||
                      (limits_.upper - state.q).minCoeff() <= limit_margin_rad_;
  telemetry_.verdict = give_up_.Update(exploration_scale_, p_WE, pinned, dt_);
  telemetry_.q_d = state.q;
  telemetry_.p_d_W = p_d_W_;
  telemetry_.d_hat_W = estimate.d_hat_W;
  telemetry_.estimate_valid = estimate.valid();
  telemetry_.explore_W = explore_W;
  telemetry_.searching = search_.phase() == controller::SearchPhase::kSearching;
  telemetry_.f_hat_WE = f_hat_W_;
  telemetry_.exploration_scale = exploration_scale_;
  telemetry_.base_command_W = b_dot_W_;
}

void MobileRobotController::HandWrench(const RobotState& state, const Eigen::Vector3d& p_WE,
                                       Eigen::Vector3d* f_WH, Eigen::Vector3d* m_WH) const {
  // The hand's weight removed (tool-load compensation from the model; the hand's inertia is left
  // in, as a real robot's compensation leaves it).
  const Eigen::Isometry3d X_WS = data_.X_WL[sensor_.link_index] * sensor_.X_LS;
  const Eigen::Vector3d p_WS = X_WS.translation();
  const Eigen::Vector3d load_W = -sensor_.inertial_S.mass_kg * gravity_W_;
  const Eigen::Vector3d p_W_load = X_WS * sensor_.inertial_S.p_LC;
  *f_WH = X_WS.linear() * state.f_S - load_W;
  *m_WH = X_WS.linear() * state.m_S - (p_W_load - p_WS).cross(load_W) -
          (p_WE - p_WS).cross(*f_WH);  // about the grasp point E
}

bool MobileRobotController::MoveCompliantFrame(const RobotState& state, const Eigen::Vector3d& p_WE,
                                               const Eigen::Vector3d& dp_W,
                                               const Eigen::Vector3d& explore_W) noexcept {
  Eigen::Vector3d f_WH, m_WH;
  HandWrench(state, p_WE, &f_WH, &m_WH);
  // Eqs. (4)-(5) on p_d, the force limit on the commanded static force K_p (p_d - p) or, with
  // mobile.measured_force, on the force the wrist sensor measures.
  f_hat_W_ = mobile_.measured_force
                 ? f_WH
                 : Eigen::Vector3d(mobile_.admittance.stiffness_N_per_m * dp_W);
  exploration_scale_ = controller::ExplorationScale(f_hat_W_.norm(), mobile_.force_limit);
  p_d_W_ += dt_ * controller::CartesianSetpointVelocity(explore_W, dp_W, exploration_scale_,
                                                         cartesian_);
  // Eq. (3).
  admittance_.Update(f_WH, m_WH, p_d_W_, dt_);
  // A hand that cannot follow C (a joint at its limit, an obstacle) must not let C run away: C is
  // pulled back to within max_error of the hand, and comes to rest there.
  const Eigen::Vector3d lag_W = admittance_.X_WC().translation() - p_WE;
  const bool lagging = lag_W.norm() > mobile_.tracking.max_error_m;
  if (lagging) {
    Eigen::Isometry3d X_WC = admittance_.X_WC();
    X_WC.translation() = p_WE + mobile_.tracking.max_error_m * lag_W.normalized();
    admittance_.Reset(X_WC);
  }
  return lagging;
}

void MobileRobotController::StepBase(const RobotState& state, const Eigen::Isometry3d& X_WP,
                                     const Eigen::Vector3d& p_WE,
                                     const controller::DampedPseudoInverse6& J_pinv) noexcept {
  if (!mobile_.base.enabled) {
    telemetry_.quality = controller::JointLimitQuality(state.q, limits_);
    telemetry_.min_zone_distance_m = 0;
    telemetry_.zone_active_links = 0;
    b_dot_W_.setZero();
    return;
  }
  const int count = zone_.Distances(data_, X_WP, zone_distances_.data());
  base_input_.num_links = count;
  for (int i = 0; i < count; ++i) {
    const geometry::ZoneDistance& d = zone_distances_[i];
    controller::ZoneLinkInput& link = base_input_.links[i];
    link.distance_m = d.distance_m;
    link.p_link_W = d.p_W_on_link;
    link.p_zone_W = d.p_W_on_zone;
    link.n_W = d.n_W;
    // Only a link the field has active repels (the law reads its Jacobian alone).
    if (base_law_.zone.Active(d.distance_m)) {
      geometry::PointJacobian(chain_, data_, d.link_index, d.p_W_on_link, &J_point_);
      link.Jp_link = J_point_.topRows<3>();
    }
  }
  base_input_.num_obstacles = 0;
  if (obstacles_) {
    const int near = obstacles_->Nearest(X_WP, base_law_.obstacles.influence_m,
                                         obstacle_distances_.data(), controller::kMaxObstacles);
    for (int k = 0; k < near; ++k) {
      const geometry::PlatformObstacle& o = obstacle_distances_[static_cast<std::size_t>(k)];
      controller::ObstacleInput& input = base_input_.obstacles[static_cast<std::size_t>(k)];
      input.distance_m = o.distance_m;
      input.n_W = o.n_W;
      input.p_platform_W = o.p_W_on_platform;
    }
    base_input_.num_obstacles = near;
  }
  base_input_.J_arm_WE = J_;
  base_input_.p_WE = p_WE;
  base_input_.p_WP = X_WP.translation();
  base_input_.q = state.q;
  const controller::BaseCommand base =
      controller::ComputeBaseCommand(base_input_, J_pinv, base_law_, b_dot_W_, dt_);
  b_dot_W_ = base.b_dot_W;
  // Eq. (8) moves the base on the premise that the arm compensates its motion at the hand. A
  // measured hand force past the limit says the arm is not (a joint at its limit, the hand held
  // by the mechanism): the base then slows, over the limit's band, to a stand, instead of
  // dragging the hand (a crank turned back at 130-240 N by the UR5 with its shoulder at -180 deg).
  if (mobile_.measured_force) {
    const double over =
        (f_hat_W_.norm() - mobile_.force_limit.limit_N) / mobile_.force_limit.band_N;
    b_dot_W_ *= std::clamp(1 - over, 0.0, 1.0);
  }
  telemetry_.quality = base.quality;
  telemetry_.min_zone_distance_m = base.min_distance_m;
  telemetry_.min_obstacle_distance_m = base.min_obstacle_distance_m;
  telemetry_.active_obstacles = base.active_obstacles;
  telemetry_.zone_active_links = base.active_links;
  telemetry_.quality_gradient = base.quality_gradient;
}

void MobileRobotController::CommandArm(const RobotState& state, const Eigen::Vector3d& p_WE,
                                       const controller::BaseJacobian& J_bE,
                                       const controller::DampedPseudoInverse6& J_pinv,
                                       RobotCommand* command) const noexcept {
  // Eq. (8): the arm tracks C's twist (plus a position-error correction: the servo's
  // integration drifts) minus what the platform's motion already does to the hand. The hand's
  // orientation has no target (zero rotational stiffness at a caging grasp): it follows C's
  // damped rotation and, in the arm's null space of hand translation, the ascent of eq. (9)
  // (the posture term the joint laws use, here with unit stiffness: no hand motion).
  const TrackingParams& tracking = mobile_.tracking;
  controller::Twist6 twist_W;
  twist_W.head<3>() =
      admittance_.v_WC() + tracking.gain_per_s * (admittance_.X_WC().translation() - p_WE);
  twist_W.tail<3>() = admittance_.w_WC();
  // A real arm's Cartesian speed limits: a force spike must not fling the hand.
  const double speed = twist_W.head<3>().norm();
  if (speed > tracking.max_speed_m_per_s) twist_W.head<3>() *= tracking.max_speed_m_per_s / speed;
  const double rate = twist_W.tail<3>().norm();
  if (rate > tracking.max_rate_rad_per_s) twist_W.tail<3>() *= tracking.max_rate_rad_per_s / rate;
  const controller::Twist6 arm_twist_W = controller::CompensatedArmTwist(twist_W, J_bE, b_dot_W_);
  controller::VectorJ qdot = J_pinv.Times(arm_twist_W);
  qdot += controller::NullSpacePostureVelocity(state.q, J_.topRows<3>(), unit_stiffness_, limits_,
                                               null_space_);
  // Within the joints' speed limits, direction kept.
  double over = 1;
  for (int i = 0; i < qdot.size(); ++i) over = std::max(over, std::abs(qdot[i]) / qdot_limit_[i]);
  command->mode = CommandMode::kJointVelocity;
  command->qdot_rad_per_s = qdot / over;
  command->base_velocity_W = b_dot_W_;
}

}  // namespace ajar::robot
