#include "pull_controller.h"

#include <stdexcept>

namespace pull_example {

PullController::PullController(const ajar::robot::ControllerContext& context, PullParams params)
    : params_(params),
      chain_(context.chain),
      X_WB_(context.X_WB),
      dt_s_(context.control_period_s),
      limits_(context.joint_limits),
      data_(context.chain) {
  if (!ajar::robot::RobotTakes(context.actuation, ajar::robot::CommandMode::kJointSetpoint))
    throw std::invalid_argument("the pull controller needs a robot that takes joint set-points");
}

void PullController::Start(const ajar::robot::RobotState& state, const ajar::robot::TaskHint& hint) {
  u_W_ = hint.initial_direction_W.normalized();
  q_d_ = state.q;
  ajar::geometry::ForwardKinematics(chain_, X_WB_, q_d_, &data_);
  p_d_W_ = data_.X_WE.translation();
  telemetry_.q_d = q_d_;
  telemetry_.d_hat_W = u_W_;
  telemetry_.explore_W = u_W_;
}

void PullController::Update(const ajar::robot::RobotState& state,
                            ajar::robot::RobotCommand* command) noexcept {
  // Where the hand is (the robot's model at the measured q).
  ajar::geometry::ForwardKinematics(chain_, X_WB_, state.q, &data_);
  const Eigen::Vector3d p_WE = data_.X_WE.translation();
  // p_d advances along u, held within max_lead of the hand along u.
  p_d_W_ += params_.speed_m_per_s * dt_s_ * u_W_;
  const double lead_m = (p_d_W_ - p_WE).dot(u_W_);
  if (lead_m > params_.max_lead_m) p_d_W_ -= (lead_m - params_.max_lead_m) * u_W_;
  // q_d follows p_d: one damped least-squares step on the set-point arm.
  ajar::geometry::ForwardKinematics(chain_, X_WB_, q_d_, &data_);
  ajar::geometry::EndEffectorJacobian(chain_, data_, &J_);
  const auto J_p = J_.topRows<3>();
  const Eigen::Matrix3d A =
      J_p * J_p.transpose() + params_.damping_m * params_.damping_m * Eigen::Matrix3d::Identity();
  const Eigen::Vector3d e_W = p_d_W_ - data_.X_WE.translation();
  q_d_ += J_p.transpose() * A.ldlt().solve(e_W);
  q_d_ = q_d_.cwiseMax(limits_.lower).cwiseMin(limits_.upper);

  command->mode = ajar::robot::CommandMode::kJointSetpoint;
  command->q_d_rad = q_d_;
  telemetry_.q_d = q_d_;
  telemetry_.p_d_W = p_d_W_;
}

}  // namespace pull_example
