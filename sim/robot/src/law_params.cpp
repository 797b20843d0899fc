#include "ajar/robot/law_params.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <initializer_list>
#include <limits>
#include <map>
#include <mutex>
#include <random>
#include <sstream>
#include <string_view>
#include <utility>

namespace ajar::robot {
namespace {

// A law's problem named by the parameter file's field: `renames` maps a law's field to the
// file's; any other field is the file's `prefix`.<field>.
ConfigCheck InFile(ConfigCheck check, const std::string& prefix,
                   std::initializer_list<std::pair<std::string_view, std::string_view>> renames) {
  if (!check) return check;
  for (const auto& [law, file] : renames) {
    if (check->field == law) {
      check->field = file;
      return check;
    }
  }
  if (!prefix.empty()) return check->Within(prefix);
  return check;
}

}  // namespace

ConfigCheck TrackingParams::Validate() const {
  return FirstProblem({
      CheckNonNegative("gain_per_s", gain_per_s),
      CheckPositive("max_error_m", max_error_m),
      CheckPositive("max_speed_m_per_s", max_speed_m_per_s),
      CheckPositive("max_rate_rad_per_s", max_rate_rad_per_s),
  });
}

controller::BaseMotionLimits BaseMotionLimitsOf(const MobileBaseSpec& base) {
  controller::BaseMotionLimits limits;
  limits.max_speed_m_per_s = base.max_speed_m_per_s;
  limits.max_yaw_rate_rad_per_s = base.max_yaw_rate_rad_per_s;
  limits.max_accel_m_per_s2 = base.max_accel_m_per_s2;
  limits.max_yaw_accel_rad_per_s2 = base.max_yaw_accel_rad_per_s2;
  return limits;
}

ConfigCheck MobileBaseSpec::Validate() const {
  return FirstProblem({
      BaseMotionLimitsOf(*this).Validate(),
      CheckPositive("max_force_N", max_force_N),
      CheckPositive("max_torque_Nm", max_torque_Nm),
  });
}

controller::NullSpacePostureParams NullSpaceLaw(const ControllerParams& params) {
  controller::NullSpacePostureParams law;
  law.gain_per_s = params.null_space.gain_per_s;
  law.pinv_damping = params.pinv_damping;
  law.max_speed_rad_per_s = params.null_space.max_speed_rad_per_s;
  return law;
}

controller::JointSetpointParams JointLaw(const ControllerParams& params) {
  controller::JointSetpointParams law;
  law.kappa_d_N_per_s = params.joint.kappa_d_N_per_s;
  law.k_cor_per_s = params.joint.k_cor_per_s;
  law.pinv_damping = params.pinv_damping;
  law.measured_torque = params.joint.measured_torque;
  law.force_limit = params.force_limit;
  law.null_space = NullSpaceLaw(params);
  law.null_space.clearance_gain_per_s = params.joint.clearance_gain_per_s;
  law.null_space.clearance_free_angle_rad = params.joint.clearance_free_angle_rad;
  law.null_space.clearance_turn_radius_m = params.joint.clearance_turn_radius_m;
  return law;
}

controller::FollowSetpointParams FollowLaw(const ControllerParams& params) {
  controller::FollowSetpointParams law;
  law.cartesian.nu_d_m_per_s = params.follow.nu_d_m_per_s;
  law.cartesian.k_cor_per_s = params.follow.k_cor_per_s;
  law.cartesian.pinv_damping = params.pinv_damping;
  law.force_limit = params.force_limit;
  law.null_space = NullSpaceLaw(params);
  return law;
}

controller::DirectionSearchParams StartupSearchLaw(const ControllerParams& params,
                                                   ControllerKind kind) {
  controller::DirectionSearchParams law = params.startup_search;
  if (kind == ControllerKind::kFollow) law.enabled = false;
  return law;
}

controller::StallMonitorParams GiveUpLaw(const ControllerParams& params) {
  controller::StallMonitorParams law;
  law.time_s = params.give_up.time_s;
  law.stall_scale = params.startup_search.stall_scale;
  law.travel_m = params.give_up.travel_m;
  return law;
}

controller::JointImpedanceParams ImpedanceLaw(const ControllerParams& params,
                                              const geometry::KinematicChain& chain,
                                              const ImpedanceStiffness& stiffness) {
  controller::JointImpedanceParams law;
  law.stiffness_Nm_per_rad = stiffness.applied_Nm_per_rad;
  law.damping_ratio = params.impedance.damping_ratio;
  law.torque_limit_Nm = chain.effort_limits();
  return law;
}

double ImpedanceStabilityLimit(double damping_ratio) {
  const double zeta = damping_ratio;
  return 2 * (std::sqrt(zeta * zeta + 1) - zeta);
}

bool ImpedanceStiffness::bounded() const {
  return (applied_Nm_per_rad.array() < requested_Nm_per_rad.array()).any();
}

std::string ImpedanceStiffness::Describe(const geometry::KinematicChain& chain,
                                         double time_step_s) const {
  if (!bounded()) return "";
  std::ostringstream out;
  out << "joint stiffness bounded by the stability limit at " << std::setprecision(4)
      << 1 / time_step_s << " Hz:";
  const char* sep = " ";
  for (int i = 0; i < applied_Nm_per_rad.size(); ++i) {
    if (!(applied_Nm_per_rad[i] < requested_Nm_per_rad[i])) continue;
    out << sep << chain.joints()[static_cast<std::size_t>(i)].name << " "
        << std::setprecision(6) << requested_Nm_per_rad[i] << " -> " << std::setprecision(4)
        << applied_Nm_per_rad[i] << " N m/rad (" << std::setprecision(2) << std::scientific
        << min_inertia_kg_m2[i] << std::defaultfloat << " kg m^2)";
    sep = ", ";
  }
  return out.str();
}

namespace {

// The smallest effective inertia of each joint over kImpedanceInertiaSamples configurations.
controller::VectorJ SampledMinInertia(const geometry::KinematicChain& chain) {
  const int n = chain.num_joints();
  const controller::JointLimits limits = chain.limits();
  controller::VectorJ min_inertia =
      controller::VectorJ::Constant(n, std::numeric_limits<double>::infinity());
  geometry::KinematicsData data(chain);
  controller::MatrixJ M(n, n);
  controller::VectorJ q(n);
  // std::mt19937_64's sequence is fixed by the standard (its distributions are not): the same
  // configurations, and so the same bound, on every platform.
  std::mt19937_64 random(0x616a6172);
  for (int sample = 0; sample <= kImpedanceInertiaSamples; ++sample) {
    for (int i = 0; i < n; ++i) {
      const double u = sample == 0 ? 0.5 : static_cast<double>(random() >> 11) * 0x1p-53;
      q[i] = sample == 0 ? std::clamp(0.0, limits.lower[i], limits.upper[i])
                         : limits.lower[i] + u * (limits.upper[i] - limits.lower[i]);
    }
    geometry::ForwardKinematics(chain, Eigen::Isometry3d::Identity(), q, &data);
    geometry::MassMatrix(chain, data, &M);
    const controller::MatrixJ M_inv = M.ldlt().solve(controller::MatrixJ::Identity(n, n));
    for (int i = 0; i < n; ++i) min_inertia[i] = std::min(min_inertia[i], 1 / M_inv(i, i));
  }
  return min_inertia;
}

// Everything SampledMinInertia reads of a chain, byte for byte: its joints' frames, axes, types
// and limits and its links' inertials.
std::string DynamicsKey(const geometry::KinematicChain& chain) {
  std::string key;
  const auto put = [&key](const double* values, std::size_t count) {
    key.append(reinterpret_cast<const char*>(values), count * sizeof(double));
  };
  for (const geometry::ChainJoint& joint : chain.joints()) {
    put(joint.X_PJ.matrix().data(), 16);
    put(joint.axis_J.data(), 3);
    const double rest[3] = {static_cast<double>(joint.type), joint.lower, joint.upper};
    put(rest, 3);
  }
  for (const geometry::ChainLink& link : chain.links()) {
    put(&link.inertial.mass_kg, 1);
    put(link.inertial.p_LC.data(), 3);
    put(link.inertial.I_C_L.data(), 9);
  }
  return key;
}

// The sampled inertia of the chains seen in this process: the layer and the law of every
// episode of one robot need it (257 mass matrices, about 1 ms each time). A sweep that perturbs
// the robot's masses makes a new chain per episode: the memo then starts again past a bound.
controller::VectorJ MinInertia(const geometry::KinematicChain& chain) {
  static std::mutex mutex;
  static std::map<std::string, controller::VectorJ> memo;
  constexpr std::size_t kMaxChains = 64;
  std::string key = DynamicsKey(chain);
  {
    const std::lock_guard<std::mutex> lock(mutex);
    if (const auto found = memo.find(key); found != memo.end()) return found->second;
  }
  controller::VectorJ min_inertia = SampledMinInertia(chain);
  const std::lock_guard<std::mutex> lock(mutex);
  if (memo.size() >= kMaxChains) memo.clear();
  memo.emplace(std::move(key), min_inertia);
  return min_inertia;
}

}  // namespace

ImpedanceStiffness ImpedanceStiffnessOf(const ImpedanceParams& impedance,
                                        const geometry::KinematicChain& chain,
                                        double time_step_s) {
  const int n = chain.num_joints();
  ImpedanceStiffness out;
  out.requested_Nm_per_rad = controller::VectorJ::Constant(n, impedance.stiffness_Nm_per_rad);
  out.min_inertia_kg_m2 = MinInertia(chain);
  const double h = kImpedanceStabilityShare * ImpedanceStabilityLimit(impedance.damping_ratio);
  out.limit_Nm_per_rad = out.min_inertia_kg_m2 * (h * h / (time_step_s * time_step_s));
  out.applied_Nm_per_rad = out.requested_Nm_per_rad.cwiseMin(out.limit_Nm_per_rad);
  return out;
}

controller::CartesianSetpointParams MobileCartesianLaw(const MobileControllerParams& mobile,
                                                       double pinv_damping) {
  controller::CartesianSetpointParams law;
  law.nu_d_m_per_s = mobile.cartesian.nu_d_m_per_s;
  law.k_cor_per_s = mobile.cartesian.k_cor_per_s;
  law.pinv_damping = pinv_damping;
  return law;
}

controller::BaseLawParams BaseLaw(const MobileControllerParams& mobile, double pinv_damping,
                                  const MobileBaseSpec& base,
                                  const controller::JointLimits& arm_limits) {
  controller::BaseLawParams law;
  law.quality = mobile.base.workspace;
  law.zone = mobile.base.repulsion;
  law.obstacles = mobile.base.obstacles;
  law.limits = BaseMotionLimitsOf(base);
  law.arm_limits = arm_limits;
  law.pinv_damping = pinv_damping;
  return law;
}

ConfigCheck ValidateMobileParams(const MobileControllerParams& mobile,
                                 std::optional<double> control_period_s) {
  if (ConfigCheck problem = FirstProblem({
          Within("admittance", mobile.admittance.Validate()),
          // pinv_damping is the whole file's, checked with the set-point laws.
          InFile(MobileCartesianLaw(mobile, 0).Validate(), "cartesian", {}),
          Within("force_limit", mobile.force_limit.Validate()),
          Within("tracking", mobile.tracking.Validate()),
          Within("base.workspace", mobile.base.workspace.Validate()),
          Within("base.repulsion", mobile.base.repulsion.Validate()),
          Within("base.obstacles", mobile.base.obstacles.Validate()),
          Within("zone", mobile.zone.Validate()),
      }))
    return problem;
  if (!control_period_s) return std::nullopt;
  // Eq. (3)'s explicit integration is stable only below a step size set by M, D and K.
  const double limit_s = controller::AdmittanceStableStepLimit(mobile.admittance);
  if (*control_period_s < limit_s) return std::nullopt;
  return ConfigProblem{
      "admittance", "a control period of " + FormatValue(*control_period_s) + " s",
      "a period below " + FormatValue(limit_s) + " s",
      "at a control period (the world's time_step_s) of " + FormatValue(*control_period_s) +
          " s the admittance's integration is unstable (it needs a step below " +
          FormatValue(limit_s) + " s: more mass or less stiffness)"};
}

ConfigCheck ValidateControllerParams(const ControllerParams& params,
                                     std::optional<double> control_period_s) {
  // The impedance law as the layer makes it, here of one joint with a unit effort limit: what
  // the section sets.
  const controller::JointImpedanceParams impedance{
      controller::VectorJ::Constant(1, params.impedance.stiffness_Nm_per_rad),
      params.impedance.damping_ratio, controller::VectorJ::Ones(1)};
  return FirstProblem({
      InFile(JointLaw(params).Validate(), "",
             {{"kappa_d_N_per_s", "joint.kappa_d_N_per_s"},
              {"k_cor_per_s", "joint.k_cor_per_s"},
              {"null_space.clearance_gain_per_s", "joint.forearm_clearance.gain_per_s"},
              {"null_space.clearance_free_angle_rad", "joint.forearm_clearance.free_angle_deg"},
              {"null_space.clearance_turn_radius_m", "joint.forearm_clearance.turn_radius_m"},
              {"null_space.pinv_damping", "pinv_damping"}}),
      InFile(FollowLaw(params).Validate(), "",
             {{"cartesian.nu_d_m_per_s", "follow.nu_d_m_per_s"},
              {"cartesian.k_cor_per_s", "follow.k_cor_per_s"},
              {"cartesian.pinv_damping", "pinv_damping"}}),
      Within("estimator", params.estimator.Validate()),
      Within("startup_search", params.startup_search.Validate()),
      InFile(GiveUpLaw(params).Validate(), "give_up",
             {{"stall_scale", "startup_search.stall_scale"}}),
      InFile(impedance.Validate(1), "impedance",
             {{"stiffness_Nm_per_rad[0]", "impedance.stiffness_Nm_per_rad"}}),
      params.mobile ? Within("mobile", ValidateMobileParams(*params.mobile, control_period_s))
                    : std::nullopt,
  });
}

}  // namespace ajar::robot
