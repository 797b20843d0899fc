#pragma once
// `ajar run` and `ajar list`: one episode, and a world's mechanisms.
//
//   ajar run  [--world FILE] [--mechanism NAME | --random-mechanism SEED [--random-ranges FILE]
//             [--describe]]
//             [--start home|grasped] [--controller joint|follow|cartesian | --controller-plugin LIB]
//             [--hold-base] [--params FILE] [--set PATH=VALUE]... [--perturbed KEY=VALUE]...
//             [--faults FILE] [--seed N] [--trace FILE.csv] [--json]
//   ajar list [--world FILE]
//
// `--set` overrides one value of the parameter file as a suite's `grid:` does (a dotted path, the
// value checked by the parameter file's own reader); `--perturbed` sets the mechanism's mass_kg,
// damping, friction, spring_stiffness or spring_preload as a suite's perturbation does (the keys
// of a JSON line's `perturbed`). A random mechanism is drawn for the parameter file as it is, as
// a suite draws it, and runs with the overrides. So `ajar summary`'s rerun commands give the
// episode of the sweep again.
//
// `run` starts from the robot's home by default (README.md, "Using it"); it prints a summary, or
// with --json one object of every EpisodeResult field (result_json.h). Exit codes
// (cli_conventions.h): 0 it ran (a failed episode is a result), 1 an unusable input file, 2 a bad
// command line.
#include <CLI/CLI.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "ajar/config/world_spec.h"
#include "ajar/sim/episode.h"
#include "ajar/sim/trace_writer.h"

namespace ajar::bench {

class RunCommand {
 public:
  /// Adds the subcommand `run` to `app` (which must outlive this object).
  explicit RunCommand(CLI::App* app);
  RunCommand(const RunCommand&) = delete;
  RunCommand& operator=(const RunCommand&) = delete;

  bool parsed() const { return run_->parsed(); }
  /// Runs the parsed command; returns the exit code. Throws ConfigError (geometry::ModelError
  /// among them) for an unusable input file, std::runtime_error for an unwritable trace.
  int Run() const;

 private:
  // --hold-base applied to `world`; false (having said why) for a robot without a base.
  bool HoldBase(config::WorldSpec* world) const;
  // --set, --faults and --hold-base applied to `world`, in that order; false (having said why)
  // for an override the parameter reader rejects or a robot without a base.
  bool ApplySettings(config::WorldSpec* world) const;
  // --perturbed applied to mechanism `index` of `world`; false (having said why) for a bad one.
  bool ApplyPerturbed(config::WorldSpec* world, int index) const;
  // The options of --controller, --controller-plugin, --seed and --start; false (having said why)
  // for a law the robot cannot run.
  bool MakeOptions(const config::WorldSpec& world, sim::EpisodeOptions* options) const;
  // A start from home needs the world's robot.home_deg: false (having said so) when the episode
  // cannot start where asked.
  bool StartUsable(const config::WorldSpec& world, const sim::EpisodeOptions& options) const;
  // Runs mechanism `index` of `world` (traced when `trace`) and prints the result: the JSON
  // object, or `heading` and the summary.
  void RunAndPrint(const config::WorldSpec& world, int index, const sim::EpisodeOptions& options,
                   sim::TraceWriter* trace, const std::string& heading) const;
  // --random-mechanism: draws it, and describes or runs it.
  int RunRandom(const config::WorldSpec& world, sim::EpisodeOptions options,
                sim::TraceWriter* trace) const;

  CLI::App* run_ = nullptr;
  std::string world_path_;
  std::string mechanism_name_;
  std::string controller_name_;  // empty: the robot's own
  std::string start_name_ = "home";
  std::string controller_plugin_;  // a user's controller (ajar/robot/controller_plugin.h)
  bool hold_base_ = false;
  std::string trace_path_;
  std::string faults_path_;
  std::uint64_t noise_seed_ = 0;
  std::string params_path_;
  std::vector<std::string> overrides_;  // --set PATH=VALUE
  std::vector<std::string> perturbed_;  // --perturbed KEY=VALUE
  bool json_ = false;
  std::string random_seed_;
  std::string random_ranges_path_;  // empty: the shipped ranges
  bool describe_ = false;
};

class ListCommand {
 public:
  /// Adds the subcommand `list` to `app` (which must outlive this object).
  explicit ListCommand(CLI::App* app);
  bool parsed() const { return list_->parsed(); }
  /// Prints the world's mechanisms, one a line: the name, then the joint type. Exit code 0;
  /// throws ConfigError for an unusable world file.
  int Run() const;

 private:
  CLI::App* list_ = nullptr;
  std::string world_path_;
};

}  // namespace ajar::bench
