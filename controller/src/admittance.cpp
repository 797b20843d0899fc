#include "ajar/controller/admittance.h"

#include <algorithm>
#include <cmath>

namespace ajar::controller {

ConfigCheck AdmittanceParams::Validate() const {
  return FirstProblem({
      CheckPositive("mass_kg", mass_kg),
      CheckPositive("damping_Ns_per_m", damping_Ns_per_m),
      CheckPositive("stiffness_N_per_m", stiffness_N_per_m),
      CheckPositive("rot_inertia_kgm2", rot_inertia_kgm2),
      CheckPositive("rot_damping_Nms_per_rad", rot_damping_Nms_per_rad),
  });
}

double AdmittanceStableStepLimit(const AdmittanceParams& params) {
  // The positive root of K h^2 + 2 D h - 4 M = 0, and h D_r = 2 M_r (header).
  const double M = params.mass_kg;
  const double D = params.damping_Ns_per_m;
  const double K = params.stiffness_N_per_m;
  const double translation = (std::sqrt(D * D + 4 * M * K) - D) / K;
  const double rotation = 2 * params.rot_inertia_kgm2 / params.rot_damping_Nms_per_rad;
  return std::min(translation, rotation);
}

CartesianAdmittance::CartesianAdmittance(const AdmittanceParams& params) : params_(params) {
  ThrowIfInvalid("CartesianAdmittance", params.Validate());
}

void CartesianAdmittance::Reset(const Eigen::Isometry3d& X_WC) {
  q_WC_ = Eigen::Quaterniond(X_WC.rotation()).normalized();
  X_WC_.linear() = q_WC_.toRotationMatrix();
  X_WC_.translation() = X_WC.translation();
  v_WC_.setZero();
  w_WC_.setZero();
}

void CartesianAdmittance::Update(const Eigen::Vector3d& f_WH, const Eigen::Vector3d& m_WH,
                                 const Eigen::Vector3d& p_d_W, double dt_s) noexcept {
  // Translation: velocity first, then the position with the new velocity (semi-implicit Euler).
  const Eigen::Vector3d p_WC = X_WC_.translation();
  const Eigen::Vector3d a_WC =
      (-f_WH - params_.damping_Ns_per_m * v_WC_ - params_.stiffness_N_per_m * (p_WC - p_d_W)) /
      params_.mass_kg;
  v_WC_ += dt_s * a_WC;
  X_WC_.translation() = p_WC + dt_s * v_WC_;

  // Rotation: zero stiffness, the same scheme; w is in W: its increment multiplies from the left.
  const Eigen::Vector3d w_dot_WC =
      (-m_WH - params_.rot_damping_Nms_per_rad * w_WC_) / params_.rot_inertia_kgm2;
  w_WC_ += dt_s * w_dot_WC;
  const double angle_rad = w_WC_.norm() * dt_s;
  if (angle_rad > 0) {  // AngleAxis needs a unit axis; no turn needs no update
    q_WC_ =
        (Eigen::Quaterniond(Eigen::AngleAxisd(angle_rad, w_WC_.normalized())) * q_WC_).normalized();
    X_WC_.linear() = q_WC_.toRotationMatrix();
  }
}

}  // namespace ajar::controller
