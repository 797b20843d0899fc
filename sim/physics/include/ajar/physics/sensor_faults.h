#pragma once
// The robot's imperfect senses (config.h, SensorFaults): what its encoders, its wrist sensor and
// its control loop make of the truth. Each cycle Measure() takes the true state and returns the one
// the controller gets: joint positions with Gaussian noise, then rounded to the encoder's
// resolution; velocities with noise; the wrench and the joint torques with noise and a constant
// bias; all of it `control_delay_cycles` cycles old (until that many cycles have passed, the
// first state).
// Deterministic: the noise comes from a PortableRandom seeded with the episode's seed.
//
// Real-time contract: Measure() allocates nothing (the delay line is allocated at construction).
#include <cstdint>
#include <vector>

#include "ajar/config/world_spec.h"
#include "ajar/robot/robot_controller.h"
#include "ajar/scenario/portable_random.h"

namespace ajar::physics {

class FaultySensors {
 public:
  FaultySensors(const config::SensorFaults& faults, std::uint64_t seed);
  const robot::RobotState& Measure(const robot::RobotState& truth);

 private:
  config::SensorFaults faults_;
  scenario::PortableRandom random_;
  Eigen::Vector3d force_bias_S_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_bias_S_ = Eigen::Vector3d::Zero();
  controller::VectorJ joint_torque_bias_Nm_;  // one per joint (kMaxJoints), with a bias only
  std::vector<robot::RobotState> delay_line_;  // ring of control_delay_cycles + 1 states
  int next_ = 0;
  long measured_ = 0;
};

}  // namespace ajar::physics
