#include "ajar/physics/sensor_faults.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ajar::physics {

using config::SensorFaults;
using robot::RobotState;
using controller::VectorJ;
using config::SensorFaults;
using robot::RobotState;

namespace {

RobotState StateAt(double t) {
  RobotState s;
  s.time_s = t;
  s.q = VectorJ::Constant(3, 0.5 + t);
  s.qdot = VectorJ::Constant(3, -t);
  s.has_wrench = true;
  s.f_S = Eigen::Vector3d(1, 2, 3);
  s.m_S = Eigen::Vector3d(0.1, 0.2, 0.3);
  return s;
}

TEST(FaultySensorsTest, IdealSensorsPassTheTruthThrough) {
  FaultySensors sensors(SensorFaults{}, 7);
  const RobotState truth = StateAt(0.25);
  const RobotState& seen = sensors.Measure(truth);
  EXPECT_EQ(seen.q, truth.q);
  EXPECT_EQ(seen.qdot, truth.qdot);
  EXPECT_EQ(seen.f_S, truth.f_S);
}

// With a delay of k cycles the controller gets the state of k cycles ago, and the first state
// until k cycles have passed.
TEST(FaultySensorsTest, DelayHandsOutTheStateOfKCyclesAgo) {
  SensorFaults faults;
  faults.control_delay_cycles = 2;
  FaultySensors sensors(faults, 1);
  const double expected[] = {0, 0, 0, 1, 2, 3, 4};
  for (int cycle = 0; cycle < 7; ++cycle)
    EXPECT_EQ(sensors.Measure(StateAt(cycle)).time_s, expected[cycle]) << cycle;
}

TEST(FaultySensorsTest, EncodersRoundToTheirResolution) {
  SensorFaults faults;
  faults.encoder_resolution_rad = 0.25;
  FaultySensors sensors(faults, 1);
  RobotState truth = StateAt(0);
  truth.q << 0.1, 0.13, -0.37;
  const RobotState& seen = sensors.Measure(truth);
  EXPECT_EQ(seen.q[0], 0.0);
  EXPECT_EQ(seen.q[1], 0.25);
  EXPECT_EQ(seen.q[2], -0.25);
}

// Noise: zero mean, the configured standard deviation (to 3 % over 20000 draws); the bias has the
// configured magnitude and stays; the same seed gives the same draws.
TEST(FaultySensorsTest, NoiseAndBiasHaveTheirConfiguredSize) {
  SensorFaults faults;
  faults.velocity_noise_rad_per_s = 0.01;
  faults.ft_force_bias_N = 2.0;
  faults.ft_force_noise_N = 0.5;
  FaultySensors sensors(faults, 42);
  FaultySensors twin(faults, 42);
  const RobotState truth = StateAt(0);
  const int draws = 20000;
  double sum = 0, sum_sq = 0;
  Eigen::Vector3d force_sum = Eigen::Vector3d::Zero();
  for (int k = 0; k < draws; ++k) {
    const RobotState& seen = sensors.Measure(truth);
    EXPECT_EQ(seen.qdot, twin.Measure(truth).qdot);
    const double e = seen.qdot[0] - truth.qdot[0];
    sum += e;
    sum_sq += e * e;
    force_sum += seen.f_S - truth.f_S;
  }
  EXPECT_NEAR(sum / draws, 0.0, 3 * 0.01 / std::sqrt(draws));
  EXPECT_NEAR(std::sqrt(sum_sq / draws), 0.01, 0.03 * 0.01);
  // The mean force error is the bias (noise averages out to 0.5 / sqrt(20000) = 0.004 N).
  EXPECT_NEAR((force_sum / draws).norm(), 2.0, 0.02);
  FaultySensors other(faults, 43);
  EXPECT_NE(other.Measure(truth).qdot, FaultySensors(faults, 42).Measure(truth).qdot);
}

// Joint torque sensors: each reading offset by the bias, its sign drawn per joint, plus noise of
// the configured size (to 3 % over 20000 draws); a state without torque sensors is left alone.
TEST(FaultySensorsTest, JointTorqueSensorsGetTheirBiasAndNoise) {
  SensorFaults bias_only;
  bias_only.joint_torque_bias_Nm = 0.3;
  RobotState truth = StateAt(0);
  truth.has_joint_torque = true;
  truth.tau_J_Nm = VectorJ::Constant(3, 2.0);
  FaultySensors biased(bias_only, 5);
  const RobotState first = biased.Measure(truth);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(std::abs(first.tau_J_Nm[i] - 2.0), 0.3, 1e-15) << i;
  EXPECT_EQ(biased.Measure(truth).tau_J_Nm, first.tau_J_Nm);  // it stays
  EXPECT_EQ(first.q, truth.q);  // nothing else changes

  SensorFaults noise_only;
  noise_only.joint_torque_noise_Nm = 0.1;
  FaultySensors noisy(noise_only, 9);
  double sum = 0, sum_sq = 0;
  const int draws = 20000;
  for (int k = 0; k < draws; ++k) {
    const double e = noisy.Measure(truth).tau_J_Nm[1] - 2.0;
    sum += e;
    sum_sq += e * e;
  }
  EXPECT_NEAR(sum / draws, 0.0, 3 * 0.1 / std::sqrt(draws));
  EXPECT_NEAR(std::sqrt(sum_sq / draws), 0.1, 0.03 * 0.1);

  RobotState no_sensors = StateAt(0);  // has_joint_torque false
  EXPECT_EQ(FaultySensors(noise_only, 9).Measure(no_sensors).tau_J_Nm.size(), 0);
}

}  // namespace
}  // namespace ajar::physics
