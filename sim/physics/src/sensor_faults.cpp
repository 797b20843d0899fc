#include "ajar/physics/sensor_faults.h"

#include <cmath>

namespace ajar::physics {

using config::SensorFaults;
using robot::RobotState;
using scenario::PortableRandom;

namespace {

// A direction uniformly distributed on the unit sphere (three Gaussians, normalised).
Eigen::Vector3d RandomDirection(PortableRandom* random) {
  for (;;) {
    const Eigen::Vector3d v(random->Gaussian(), random->Gaussian(), random->Gaussian());
    if (v.norm() > 1e-6) return v.normalized();
  }
}

}  // namespace

FaultySensors::FaultySensors(const SensorFaults& faults, std::uint64_t seed)
    : faults_(faults),
      random_(seed),
      delay_line_(static_cast<std::size_t>(faults.control_delay_cycles) + 1) {
  force_bias_S_ = faults.ft_force_bias_N * RandomDirection(&random_);
  torque_bias_S_ = faults.ft_torque_bias_Nm * RandomDirection(&random_);
  // Drawn only when there is a bias, after the others: files without one draw what they drew.
  if (faults.joint_torque_bias_Nm > 0) {
    joint_torque_bias_Nm_.resize(controller::kMaxJoints);
    for (int i = 0; i < controller::kMaxJoints; ++i)
      joint_torque_bias_Nm_[i] = random_.Uniform01() < 0.5 ? -faults.joint_torque_bias_Nm
                                                         : faults.joint_torque_bias_Nm;
  }
}

const RobotState& FaultySensors::Measure(const RobotState& truth) {
  RobotState& slot = delay_line_[static_cast<std::size_t>(next_)];
  slot = truth;
  for (int i = 0; i < slot.q.size(); ++i) {
    if (faults_.encoder_noise_rad > 0) slot.q[i] += faults_.encoder_noise_rad * random_.Gaussian();
    if (faults_.encoder_resolution_rad > 0)
      slot.q[i] =
          faults_.encoder_resolution_rad * std::round(slot.q[i] / faults_.encoder_resolution_rad);
    if (faults_.velocity_noise_rad_per_s > 0)
      slot.qdot[i] += faults_.velocity_noise_rad_per_s * random_.Gaussian();
  }
  if (slot.has_wrench) {
    slot.f_S += force_bias_S_;
    slot.m_S += torque_bias_S_;
    for (int k = 0; k < 3; ++k) {
      if (faults_.ft_force_noise_N > 0)
        slot.f_S[k] += faults_.ft_force_noise_N * random_.Gaussian();
      if (faults_.ft_torque_noise_Nm > 0)
        slot.m_S[k] += faults_.ft_torque_noise_Nm * random_.Gaussian();
    }
  }
  if (slot.has_joint_torque) {
    for (int i = 0; i < slot.tau_J_Nm.size(); ++i) {
      if (faults_.joint_torque_bias_Nm > 0) slot.tau_J_Nm[i] += joint_torque_bias_Nm_[i];
      if (faults_.joint_torque_noise_Nm > 0)
        slot.tau_J_Nm[i] += faults_.joint_torque_noise_Nm * random_.Gaussian();
    }
  }
  const int size = static_cast<int>(delay_line_.size());
  next_ = (next_ + 1) % size;
  ++measured_;
  // The oldest state held: the slot written `size - 1` cycles ago, or the first one.
  const long age = std::min<long>(measured_ - 1, size - 1);
  return delay_line_[static_cast<std::size_t>(((next_ - 1 - age) % size + size) % size)];
}

}  // namespace ajar::physics
