#include "plot_deadband.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <vector>

#include "ajar/config/world_file.h"
#include "ajar/controller/mobile_base.h"
#include "ajar/robot/mobile_robot_controller.h"
#include "ajar/robot/robot_model.h"
#include "ajar/robot/start_grasp.h"
#include "cli_conventions.h"
#include "plot_command.h"
#include "plot_script.h"

namespace ajar::bench {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;
constexpr double kEstimateTravel_m = 0.02;  // as EpisodeResult::max_estimate_error_deg counts
constexpr double kSameDirection_rad = 1e-6;  // the replay and the controller agree to rounding

controller::ConstraintEstimatorParams WithoutDeadband(
    controller::ConstraintEstimatorParams params) {
  params.deadband_m_per_s = 0;
  return params;
}

// The truth as the controller would see it with perfect sensors: late by the same cycles.
config::SensorFaults DelayOnly(const config::SensorFaults& faults) {
  config::SensorFaults delay_only;
  delay_only.control_delay_cycles = faults.control_delay_cycles;
  return delay_only;
}

// One step of one run.
struct DeadbandStep {
  double time_s = 0;
  double opening = 0;          // rad or m
  double travel_m = 0;         // the handle's path length so far
  double error_deg = 0;        // angle(d_hat, t), the controller's estimate
  bool estimate_valid = false;  // the controller's telemetry
  double speed_m_per_s = 0;       // filtered, as the controller saw it (EstimatorReplay)
  double true_speed_m_per_s = 0;  // filtered true velocity
  double noise_m_per_s = 0;       // |filtered seen - filtered true|
  bool replay_agrees = false;     // the replay's estimate is the controller's
};

struct DeadbandRun {
  std::string name;  // "deadband" or "no_deadband"
  double deadband_m_per_s = 0;
  sim::EpisodeResult result;
  std::vector<DeadbandStep> steps;

  long valid_steps() const {
    return std::count_if(steps.begin(), steps.end(),
                         [](const DeadbandStep& s) { return s.estimate_valid; });
  }
  long agreeing_steps() const {
    return std::count_if(steps.begin(), steps.end(),
                         [](const DeadbandStep& s) { return s.replay_agrees; });
  }
  /// When the handle had travelled 2 cm, s; nan if it never did.
  double time_to_travel_s() const {
    for (const DeadbandStep& s : steps)
      if (s.travel_m >= kEstimateTravel_m) return s.time_s;
    return std::nan("");
  }
  /// The largest estimate error before (false) or from (true) 2 cm of handle travel, deg.
  double max_error_deg(bool after_travel) const {
    double worst = 0;
    for (const DeadbandStep& s : steps)
      if ((s.travel_m >= kEstimateTravel_m) == after_travel) worst = std::max(worst, s.error_deg);
    return worst;
  }
};

DeadbandRun RunWithDeadband(const std::string& name, config::WorldSpec world, int index,
                            double deadband_m_per_s, std::uint64_t seed) {
  world.params.estimator.deadband_m_per_s = deadband_m_per_s;
  DeadbandRun run;
  run.name = name;
  run.deadband_m_per_s = deadband_m_per_s;
  EstimatorReplay replay(world, index, seed);
  Eigen::Vector3d p_WH_previous = Eigen::Vector3d::Constant(std::nan(""));
  double travel_m = 0;
  sim::EpisodeOptions options;
  options.seed = seed;
  options.observer = [&](const sim::StepSample& sample) {
    replay.Update(*sample.state);
    const robot::ControllerTelemetry& telemetry = *sample.telemetry;
    if (p_WH_previous.allFinite()) travel_m += (sample.p_WH - p_WH_previous).norm();
    p_WH_previous = sample.p_WH;
    const controller::ConstraintEstimate& estimate = replay.estimate();
    DeadbandStep step;
    step.time_s = sample.time_s;
    step.opening = sample.opening;
    step.travel_m = travel_m;
    step.error_deg =
        std::acos(std::clamp(telemetry.d_hat_W.dot(sample.tangent_W), -1.0, 1.0)) * kRadToDeg;
    step.estimate_valid = telemetry.estimate_valid;
    step.speed_m_per_s = estimate.speed_m_per_s;
    step.true_speed_m_per_s = replay.true_velocity_W().norm();
    step.noise_m_per_s = (replay.seen_velocity_W() - replay.true_velocity_W()).norm();
    const double cosine = std::clamp(estimate.d_hat_W.dot(telemetry.d_hat_W), -1.0, 1.0);
    step.replay_agrees =
        estimate.valid() == telemetry.estimate_valid && std::acos(cosine) <= kSameDirection_rad;
    run.steps.push_back(step);
  };
  run.result = sim::RunEpisode(world, index, options);
  return run;
}

// The q-quantile (0..1) of `values`; 0 for none.
double Quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0;
  const auto at = values.begin() + static_cast<long>(q * static_cast<double>(values.size() - 1));
  std::nth_element(values.begin(), at, values.end());
  return *at;
}

std::vector<double> NoiseOf(const DeadbandRun& run) {
  std::vector<double> noise;
  for (const DeadbandStep& s : run.steps) noise.push_back(s.noise_m_per_s);
  return noise;
}

void WriteCsv(const std::string& path, const std::vector<DeadbandRun>& runs,
              const config::WorldSpec& world, int index, const std::string& faults_path,
              std::uint64_t seed) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) throw std::runtime_error("cannot write the CSV file '" + path + "'");
  const config::MechanismSpec& mechanism = world.mechanisms[index];
  std::fprintf(f, "# ajar plot deadband: the estimator's dead-band on noisy velocities "
                  "(Lutscher & Cheng, Sec. 2.1)\n");
  std::fprintf(f, "# world: %s\n# mechanism: %s\n# faults: %s\n# seed: %llu\n", world.path.c_str(),
               mechanism.name.c_str(), faults_path.c_str(), static_cast<unsigned long long>(seed));
  std::fprintf(f,
               "# window_size: %d\n# deadband_m_per_s: %.9g\n# opening_unit: %s\n# target: %.9g\n",
               world.params.estimator.window_size, world.params.estimator.deadband_m_per_s,
               mechanism.rotates() ? "rad" : "m", mechanism.target);
  for (const DeadbandRun& run : runs) {
    const sim::EpisodeResult& r = run.result;
    std::fprintf(f,
                 "# run %s: deadband_m_per_s=%.9g success=%d reason=%s time_s=%.6f "
                 "time_to_2cm_s=%.6f max_error_after_2cm_deg=%.6f max_error_before_2cm_deg=%.6f "
                 "valid_steps=%ld steps=%zu replay_agreement=%ld\n",
                 run.name.c_str(), run.deadband_m_per_s, r.success ? 1 : 0, r.reason.c_str(),
                 r.time_s, run.time_to_travel_s(), run.max_error_deg(true),
                 run.max_error_deg(false), run.valid_steps(), run.steps.size(),
                 run.agreeing_steps());
  }
  std::fprintf(f, "run,time_s,opening,travel_m,error_deg,estimate_valid,speed_m_per_s,"
                  "true_speed_m_per_s,noise_m_per_s,replay_agrees\n");
  for (const DeadbandRun& run : runs) {
    for (const DeadbandStep& s : run.steps)
      std::fprintf(f, "%s,%.6f,%.9g,%.9g,%.6g,%d,%.6g,%.6g,%.6g,%d\n", run.name.c_str(), s.time_s,
                   s.opening, s.travel_m, s.error_deg, s.estimate_valid ? 1 : 0, s.speed_m_per_s,
                   s.true_speed_m_per_s, s.noise_m_per_s, s.replay_agrees ? 1 : 0);
  }
  const bool ok = std::ferror(f) == 0;
  if (std::fclose(f) != 0 || !ok)
    throw std::runtime_error("cannot write the CSV file '" + path + "'");
}

void PrintSummary(const std::vector<DeadbandRun>& runs, const std::string& mechanism,
                  const std::string& world_path, const std::string& faults_path,
                  std::uint64_t seed) {
  std::printf("plot deadband: '%s' of %s with the faults of %s, seed %llu\n", mechanism.c_str(),
              world_path.c_str(), faults_path.c_str(), static_cast<unsigned long long>(seed));
  for (const DeadbandRun& run : runs) {
    const sim::EpisodeResult& r = run.result;
    const double steps = static_cast<double>(std::max<std::size_t>(run.steps.size(), 1));
    const double travel_s = run.time_to_travel_s();
    const std::string error =
        std::isnan(travel_s)
            ? Formatted("the handle never travelled 2 cm; error at most %.2f deg",
                        run.max_error_deg(false))
            : Formatted("2 cm of handle travel at %.3f s; ", travel_s) +
                  Formatted("error at most %.2f deg after it, ", run.max_error_deg(true)) +
                  Formatted("%.2f deg before", run.max_error_deg(false));
    std::printf(
        "  dead-band %.1f mm/s: %s (%s) in %.3f s; estimate valid on %.1f%% of %zu steps; %s\n",
        1000 * run.deadband_m_per_s, r.success ? "opened" : "did not open", r.reason.c_str(),
        r.time_s, 100.0 * static_cast<double>(run.valid_steps()) / steps, run.steps.size(),
        error.c_str());
  }
  const std::vector<double> noise = NoiseOf(runs.front());
  std::printf(
      "  velocity noise after the filter (with the dead-band): median %.2f mm/s, 99th percentile "
      "%.2f mm/s, at most %.2f mm/s, against the dead-band of %.1f mm/s\n",
      1000 * Quantile(noise, 0.5), 1000 * Quantile(noise, 0.99),
      1000 * Quantile(noise, 1.0), 1000 * runs.front().deadband_m_per_s);
  for (const DeadbandRun& run : runs)
    std::printf("  replayed estimator (%s) equals the controller's on %ld of %zu steps\n",
                run.name.c_str(), run.agreeing_steps(), run.steps.size());
}

}  // namespace

EstimatorReplay::Channel::Channel(const config::SensorFaults& faults, std::uint64_t seed,
                                  const controller::ConstraintEstimatorParams& params,
                                  const Eigen::Vector3d& axis_W)
    : sensors(faults, seed), estimator(params) {
  estimator.Reset(axis_W);
}

EstimatorReplay::EstimatorReplay(const config::WorldSpec& world, int mechanism_index,
                                 std::uint64_t seed)
    : chain_(robot::LoadRobotChain(world.robot)),
      robot_(world.RobotForTask(mechanism_index)),
      data_(chain_),
      J_(6, chain_.num_joints()),
      seen_(world.params.faults, seed, world.params.estimator,
            world.mechanisms.at(mechanism_index).initial_direction_W),
      seen_raw_(world.params.faults, seed, WithoutDeadband(world.params.estimator),
                world.mechanisms.at(mechanism_index).initial_direction_W),
      truth_raw_(DelayOnly(world.params.faults), seed, WithoutDeadband(world.params.estimator),
                 world.mechanisms.at(mechanism_index).initial_direction_W) {
  const Eigen::Vector3d& p_WH = world.mechanisms[mechanism_index].p_WH;
  const auto start =
      robot::SolveStartGrasp(chain_, robot_, p_WH, robot::StartGraspSeed(chain_, robot_, p_WH));
  if (start) start_q_ = start->q;
  if (robot_.mobile_base) {
    const Eigen::Isometry3d& X_WP = robot_.mobile_base->X_WP;
    initial_.base_pose_W = Eigen::Vector3d(X_WP.translation().x(), X_WP.translation().y(),
                                           std::atan2(X_WP.linear()(1, 0), X_WP.linear()(0, 0)));
  }
  // The sensors a torque-controlled arm has: their noise is drawn as in the run (the estimator
  // does not read the torques themselves).
  if (robot_.actuation == robot::Actuation::kTorque) {
    initial_.has_joint_torque = true;
    initial_.tau_J_Nm = controller::VectorJ::Zero(chain_.num_joints());
  }
}

Eigen::Vector3d EstimatorReplay::HandVelocity_W(const robot::RobotState& state) {
  // As SetpointRobotController and MobileRobotController compute it.
  Eigen::Isometry3d X_WB = robot_.X_WB;
  std::optional<Eigen::Isometry3d> X_WP;
  if (robot_.mobile_base && state.has_base) {
    X_WP = geometry::PlatformPoseFromPlanar(state.base_pose_W);
    X_WB = *X_WP * robot_.mobile_base->X_PA;
  }
  geometry::ForwardKinematics(chain_, X_WB, state.q, &data_);
  geometry::EndEffectorJacobian(chain_, data_, &J_);
  Eigen::Vector3d v_WE = J_.topRows<3>() * state.qdot;
  if (X_WP) {
    v_WE += controller::BaseMotionJacobian(data_.X_WE.translation(), X_WP->translation())
                .topRows<3>() *
            state.base_velocity_W;
  }
  return v_WE;
}

void EstimatorReplay::Advance(Channel* channel, const robot::RobotState& truth) {
  if (!started_) channel->previous = channel->sensors.Measure(initial_);
  // This step's controller update ran on what the sensors gave after the previous step.
  channel->estimator.Update(HandVelocity_W(channel->previous));
  channel->previous = channel->sensors.Measure(truth);
}

void EstimatorReplay::Update(const robot::RobotState& truth) {
  if (!started_) {
    // The state before the first step, as the episode starts: at rest in the start grasp (where
    // the grasp cannot be solved the episode takes no step), the other fields as the first step's.
    initial_.time_s = 0;
    initial_.has_wrench = truth.has_wrench;
    initial_.has_base = truth.has_base;
    initial_.qdot = controller::VectorJ::Zero(truth.qdot.size());
    initial_.q = start_q_.size() == truth.q.size() ? start_q_ : truth.q;
  }
  for (Channel* channel : {&seen_, &seen_raw_, &truth_raw_}) Advance(channel, truth);
  started_ = true;
}

Eigen::Vector3d EstimatorReplay::seen_velocity_W() const {
  const controller::ConstraintEstimate& e = seen_raw_.estimator.estimate();
  return e.speed_m_per_s * e.d_hat_W;
}

Eigen::Vector3d EstimatorReplay::true_velocity_W() const {
  const controller::ConstraintEstimate& e = truth_raw_.estimator.estimate();
  return e.speed_m_per_s * e.d_hat_W;
}

PlotDeadbandCommand::PlotDeadbandCommand(CLI::App* app)
    : world_path_(AJAR_DEFAULT_WORLD), faults_path_(AJAR_REALISTIC_FAULTS) {
  deadband_ = PlotCommand(app)->add_subcommand(
      "deadband",
      "What the estimator's dead-band (Sec. 2.1) does with noisy velocities: one episode with "
      "and one without it (bench/plot_deadband.h)");
  deadband_->add_option("--world", world_path_, "World file (YAML)")->check(CLI::ExistingFile);
  deadband_->add_option("--mechanism", mechanism_name_, "The mechanism (default: the first)");
  deadband_
      ->add_option("--params", params_path_, "Controller parameter file (default: the world's)")
      ->check(CLI::ExistingFile);
  deadband_
      ->add_option("--faults", faults_path_, "Sensor and actuator faults (a 'faults:' section)")
      ->check(CLI::ExistingFile)
      ->capture_default_str();
  deadband_->add_option("--seed", seed_, "Seed of the sensor noise")->capture_default_str();
  deadband_->add_option("--out", out_path_, "The figure (PNG)")->capture_default_str();
  deadband_->add_option("--csv", csv_path_, "The runs as CSV (default: --out with extension .csv)");
}

int PlotDeadbandCommand::Run() const {
  config::WorldSpec world = config::LoadWorldFile(world_path_, params_path_);
  world.params.faults = config::LoadFaultsFile(faults_path_);
  const std::optional<int> found =
      MechanismIndex(world, world_path_, mechanism_name_, "ajar plot deadband");
  if (!found) return kExitUsage;
  const int index = *found;
  const double deadband_m_per_s = world.params.estimator.deadband_m_per_s;
  if (deadband_m_per_s == 0)
    std::printf("plot deadband: note: the parameter file's dead-band is already 0: both runs are "
                "the same\n");
  const std::vector<DeadbandRun> runs{
      RunWithDeadband("deadband", world, index, deadband_m_per_s, seed_),
      RunWithDeadband("no_deadband", world, index, 0.0, seed_)};
  if (runs.front().result.reason == "no-ik") {
    std::cerr << "ajar plot deadband: the start grasp on '" << world.mechanisms[index].name
              << "' of " << world_path_ << " is out of the robot's reach (no-ik): nothing to run\n";
    return kExitInputError;
  }
  const std::string csv_path = CsvPathFor(out_path_, csv_path_);
  WriteCsv(csv_path, runs, world, index, faults_path_, seed_);
  PrintSummary(runs, world.mechanisms[index].name, world_path_, faults_path_, seed_);
  std::fflush(stdout);
  return DrawFigure("ajar plot deadband", "deadband.py", csv_path, out_path_);
}

}  // namespace ajar::bench
