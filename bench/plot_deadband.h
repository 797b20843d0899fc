#pragma once
// `ajar plot deadband`: what the estimator's dead-band (Lutscher & Cheng, Sec. 2.1: "we apply
// dead-banding to exclude small, hence noisy measurements from the estimation") does with noisy
// velocities.
//
//   ajar plot deadband [--world FILE] [--mechanism NAME] [--params FILE] [--faults FILE]
//                      [--seed N] [--out FILE.png] [--csv FILE]
//
//   $ ajar plot deadband --world worlds/mobile.yaml --out /tmp/deadband.png
//
// The episode on the mechanism (default: the world's first) runs twice with the same sensor
// faults (--faults, default worlds/faults/realistic.yaml) and noise seed (--seed, default 0): once
// with the parameter file's dead-band (estimator.deadband_m_per_s), once with the dead-band 0,
// the robot's own controller. Per step of each run: the estimate error angle(d_hat, t) to the true
// tangent, whether the estimate was measured (telemetry estimate_valid), and the filtered hand
// speed |(1/N) sum v_WE| the estimator compares with the dead-band.
//
// The filtered speed is not in the controller's telemetry, so EstimatorReplay computes it again
// from the observer's true state: the same FaultySensors (same faults, same seed: the same noise
// and delay), the hand velocity as the controllers compute it (J_p qdot, plus a mobile platform's
// share J_bE b_dot at the odometry pose) and a ConstraintEstimator with the run's parameters. It
// matches the controller's estimate step for step (the CSV's replay_agreement says on how many
// steps; the state before the first step, which the observer does not see, is taken at rest in
// the start grasp, robot::SolveStartGrasp, as the episode starts). The same pipeline on the truth (the delay alone, no noise) gives the
// filtered true speed; the difference of the two filtered velocities is the noise the dead-band is
// there to reject.
//
// Output: the CSV (--csv; default: --out with the extension .csv), then the PNG (--out, default
// deadband.png) that bench/plot/deadband.py draws from it, and a summary on stdout. The CSV:
// '# key: value' lines (world, mechanism, faults, seed, window_size, deadband_m_per_s,
// opening_unit; per run 'run <name>: key=value ...' with the outcome, time_s, time_to_2cm_s,
// max_error_after_2cm_deg, max_error_before_2cm_deg, valid_steps, steps, replay_agreement), a
// header row, then one row per step of each run: run (deadband | no_deadband), time_s, opening,
// travel_m, error_deg, estimate_valid (0/1), speed_m_per_s, true_speed_m_per_s, noise_m_per_s,
// replay_agrees (0/1: the replayed estimate is the controller's).
// Exit codes (cli_conventions.h): 1 an unusable world, parameter or faults file, an unwritable
// output, or no python3 / matplotlib (the CSV is written first); 2 a bad command line.
#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>

#include "ajar/controller/constraint_estimator.h"
#include "ajar/geometry/kinematic_chain.h"
#include "ajar/physics/sensor_faults.h"
#include "ajar/sim/episode.h"

namespace ajar::bench {

class PlotDeadbandCommand {
 public:
  /// Adds the subcommand `deadband` to `app`'s `plot` (PlotCommand; `app` must outlive this object).
  explicit PlotDeadbandCommand(CLI::App* app);
  PlotDeadbandCommand(const PlotDeadbandCommand&) = delete;
  PlotDeadbandCommand& operator=(const PlotDeadbandCommand&) = delete;

  bool parsed() const { return deadband_->parsed(); }
  /// Runs the parsed command; returns the exit code. Throws ConfigError or
  /// geometry::ModelError for an unusable input file, std::runtime_error for an unwritable CSV.
  int Run() const;

 private:
  CLI::App* deadband_ = nullptr;
  std::string world_path_;
  std::string mechanism_name_;
  std::string params_path_;
  std::string faults_path_;
  std::uint64_t seed_ = 0;
  std::string out_path_ = "deadband.png";
  std::string csv_path_;
};

/// The constraint estimator of an episode's controller, computed again from the true states an
/// EpisodeOptions::observer sees (see above). Feed it every StepSample::state in order.
class EstimatorReplay {
 public:
  /// For the episode on mechanism `mechanism_index` of `world` with noise seed `seed`;
  /// `world.params` holds the faults and the estimator's parameters.
  EstimatorReplay(const config::WorldSpec& world, int mechanism_index, std::uint64_t seed);

  /// One step. Afterwards estimate() is the estimate the controller computed on this step.
  void Update(const robot::RobotState& truth);

  /// The controller's estimate (its parameters, from the state it saw).
  const controller::ConstraintEstimate& estimate() const { return seen_.estimator.estimate(); }
  /// The filtered hand velocity the controller saw, m/s in W (dead-band or not).
  Eigen::Vector3d seen_velocity_W() const;
  /// The same filter on the true velocities (the control delay alone), m/s in W.
  Eigen::Vector3d true_velocity_W() const;

 private:
  // One way from the truth to the estimator: sensors, the hand velocity, the filter.
  struct Channel {
    Channel(const config::SensorFaults& faults, std::uint64_t seed,
            const controller::ConstraintEstimatorParams& params, const Eigen::Vector3d& axis_W);
    physics::FaultySensors sensors;
    controller::ConstraintEstimator estimator;
    robot::RobotState previous;  // what the controller saw last step (the truth through `sensors`)
  };
  Eigen::Vector3d HandVelocity_W(const robot::RobotState& state);
  void Advance(Channel* channel, const robot::RobotState& truth);

  geometry::KinematicChain chain_;
  robot::RobotSpec robot_;
  geometry::KinematicsData data_;
  controller::Jacobian6 J_;
  controller::VectorJ start_q_;  // the start grasp (empty if out of reach)
  robot::RobotState initial_;       // the state before the first step
  bool started_ = false;
  Channel seen_;      // the run's estimator on the faulty state
  Channel seen_raw_;  // dead-band 0: its filtered velocity
  Channel truth_raw_;  // dead-band 0 on the truth, delayed alike
};

}  // namespace ajar::bench
