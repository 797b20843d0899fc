// ajar: run episodes of compliant robots opening unknown mechanisms, headless.
//   ajar run [--world FILE] [--mechanism NAME | --random-mechanism SEED [--describe]]
//            [--start home|grasped] [--controller joint|follow|cartesian] [--hold-base]
//            [--params FILE] [--json]
//   ajar list [--world FILE]
//   ajar plot quality ...   (bench/plot_quality.h)
//   ajar plot trace ...     (bench/plot_trace.h)
//   ajar plot deadband ...  (bench/plot_deadband.h)
//   ajar plot sweep ...     (bench/plot_sweep.h)
//   ajar replay ...         (bench/replay.h)
//   ajar tune-zone ...      (bench/tune_zone.h)
//   ajar bench, ajar summary (bench/bench_command.h)
// Exit codes (cli_conventions.h): 0 ran (a failed episode is a result, not an error), 1 unusable
// input file, 2 bad command line.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "ajar/config/world_file.h"
#include "ajar/geometry/kinematic_chain.h"
#include "ajar/robot/controller_plugin.h"
#include "ajar/robot/robot_model.h"
#include "ajar/robot/start_grasp.h"
#include "ajar/scenario/random_mechanism.h"
#include "ajar/sim/episode.h"
#include "ajar/sim/trace_writer.h"
#include "bench_command.h"
#include "cli_conventions.h"
#include "plot_deadband.h"
#include "plot_quality.h"
#include "plot_sweep.h"
#include "plot_trace.h"
#include "replay.h"
#include "result_json.h"
#include "tune_zone.h"

namespace {

using ajar::bench::kExitInputError;
using ajar::bench::kExitUsage;

void PrintSummary(const ajar::sim::EpisodeResult& r) {
  const bool rad = r.opening_unit == "rad";
  const double scale = rad ? 180.0 / M_PI : 1.0;
  const char* unit = rad ? "deg" : "m";
  std::printf("%s: %s on '%s' with the %s controller (%s)\n", r.success ? "SUCCESS" : "FAILED",
              r.success ? "opened" : "did not open", r.mechanism.c_str(), r.controller.c_str(),
              r.reason.c_str());
  std::printf("  opening %.3f of %.3f %s in %.3f s simulated (%.3f s wall, %.0fx real time)\n",
              r.opening * scale, r.target * scale, unit, r.time_s, r.wall_time_s,
              r.wall_time_s > 0 ? r.sim_time_s / r.wall_time_s : 0.0);
  std::printf("  peak handle force %.1f N, force across the motion %.1f%%, "
              "estimate error at most %.2f deg\n",
              r.peak_force_N, 100.0 * r.perp_force_ratio, r.max_estimate_error_deg);
  if (r.approached)
    std::printf("  approach from home: planned in %.1f ms (clearance %.3f m), %.3f s simulated "
                "until the hand-over\n",
                r.plan_time_ms, r.path_clearance_m, r.approach_time_s);
  if (r.has_base)
    std::printf("  base travelled %.3f m and turned %.1f deg; arm at least %.3f m from the base, "
                "%.3f m from its critical zone\n",
                r.base_travel_m, r.base_rotation_deg, r.min_arm_base_distance_m,
                r.min_arm_zone_distance_m);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"ajar: compliant robots opening unknown one-DoF mechanisms (Lutscher & Cheng)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", AJAR_VERSION);

  std::string world_path = AJAR_DEFAULT_WORLD;
  std::string mechanism_name;
  std::string controller_name;  // empty: the robot's own
  std::string start_name = "home";
  std::string controller_plugin;  // a user's controller (ajar/robot/controller_plugin.h)
  bool hold_base = false;
  std::string trace_path;
  std::string faults_path;
  std::uint64_t noise_seed = 0;
  std::string params_path;
  bool json = false;
  std::string random_seed;
  bool describe = false;

  CLI::App* run = app.add_subcommand("run", "Run one episode, starting grasped at the handle");
  run->add_option("--world", world_path, "World file (YAML)")->check(CLI::ExistingFile);
  CLI::Option* mechanism_option =
      run->add_option("--mechanism", mechanism_name, "Mechanism of the world (default: the first)");
  CLI::Option* random_option =
      run->add_option("--random-mechanism", random_seed,
                      "Draw a mechanism from this seed (0 .. 2^64-1) and run it with the world's "
                      "robot alone (worlds/README.md, \"Random mechanisms\")")
          ->excludes(mechanism_option);
  run->add_option("--controller", controller_name,
                  "Set-point law: joint (eqs. 6-7) or follow (the baseline) for a torque-controlled "
                  "arm, cartesian (eqs. 4-5 under admittance) for the mobile manipulator; default: "
                  "the robot's own")
      ->check(CLI::IsMember({"joint", "follow", "cartesian"}));
  run->add_option("--start", start_name,
                  "Where the episode starts: home (robot.home_deg; plan the approach, reach the "
                  "handle, grasp it; the default) or grasped (the hand on the handle)")
      ->check(CLI::IsMember({"home", "grasped"}));
  run->add_option("--controller-plugin", controller_plugin,
                  "Run the controller of this shared library (ajar/robot/controller_plugin.h) "
                  "instead of a built-in law")
      ->check(CLI::ExistingFile)
      ->excludes("--controller");
  run->add_flag("--hold-base", hold_base,
                "Mobile manipulator: the base holds still (the arm alone; Sec. 2.3 switched off)");
  run->add_option("--params", params_path, "Controller parameter file (default: the world's)")
      ->check(CLI::ExistingFile);
  run->add_option("--faults", faults_path,
                  "Sensor and actuator faults (a file with a 'faults:' section, e.g. "
                  "worlds/faults/realistic.yaml), replacing the parameter file's")
      ->check(CLI::ExistingFile);
  run->add_option("--seed", noise_seed, "Seed of the sensor noise (default 0)");
  run->add_option("--trace", trace_path,
                  "Write one CSV row per simulated step to this file (columns: ajar/sim/trace_writer.h)");
  CLI::Option* json_option = run->add_flag("--json", json, "Print the result as one JSON object");
  run->add_flag("--describe", describe,
                "With --random-mechanism: print the ranges and the drawn mechanism (world-file "
                "YAML) instead of running")
      ->needs(random_option)
      ->excludes(json_option);

  CLI::App* list = app.add_subcommand("list", "List the mechanisms of a world, one a line");
  list->add_option("--world", world_path, "World file (YAML)")->check(CLI::ExistingFile);

  const ajar::bench::PlotQualityCommand plot_quality(&app);
  const ajar::bench::PlotTraceCommand plot_trace(&app);
  const ajar::bench::PlotDeadbandCommand plot_deadband(&app);
  const ajar::bench::PlotSweepCommand plot_sweep(&app);
  const ajar::bench::TuneZoneCommand tune_zone(&app);
  const ajar::bench::ReplayCommand replay(&app);
  const ajar::bench::BenchCommand bench(&app);
  const ajar::bench::SummaryCommand summary(&app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return e.get_exit_code() == 0 ? code : kExitUsage;
  }

  try {
    if (plot_quality.parsed()) return plot_quality.Run();
    if (plot_trace.parsed()) return plot_trace.Run();
    if (plot_deadband.parsed()) return plot_deadband.Run();
    if (plot_sweep.parsed()) return plot_sweep.Run();
    if (tune_zone.parsed()) return tune_zone.Run();
    if (replay.parsed()) return replay.Run();
    if (bench.parsed()) return bench.Run();
    if (summary.parsed()) return summary.Run();
    ajar::config::WorldSpec world = ajar::config::LoadWorldFile(world_path, params_path);
    ajar::sim::EpisodeOptions options;
    if (!controller_name.empty()) {
      options.controller = *ajar::robot::ControllerKindFromString(controller_name);
      const std::string mismatch = ajar::sim::ControllerMismatch(world, *options.controller);
      if (!mismatch.empty()) {
        std::cerr << "ajar run: --controller: " << mismatch << "\n";
        return kExitUsage;
      }
    }
    if (!controller_plugin.empty()) {  // one that cannot be used: the episode says why
      std::string load_error;
      options.custom_controller =
          ajar::robot::LoadControllerPluginOrFailing(controller_plugin, &load_error);
      if (!load_error.empty()) std::cerr << "ajar run: " << load_error << "\n";
    }
    if (!faults_path.empty()) world.params.faults = ajar::config::LoadFaultsFile(faults_path);
    options.seed = noise_seed;
    options.start = *ajar::sim::EpisodeStartFromString(start_name);
    // A start from home needs the world's robot.home_deg: false (after saying so) when the
    // episode cannot start where asked.
    const auto start_usable = [&]() {
      if (options.start != ajar::sim::EpisodeStart::kHome || world.robot.home_rad) return true;
      std::cerr << "ajar run: --start home (the default): the robot of " << world_path
                << " has no robot.home_deg; pass --start grasped to start with the hand on the "
                   "handle\n";
      return false;
    };
    std::unique_ptr<ajar::sim::TraceWriter> trace;
    if (!trace_path.empty()) {
      trace = std::make_unique<ajar::sim::TraceWriter>(trace_path,
                                                         ajar::robot::LoadRobotChain(world.robot).num_joints());
      options.observer = [&trace](const ajar::sim::StepSample& sample) { trace->Write(sample); };
    }
    if (hold_base) {
      if (!world.robot.mobile_base || !world.params.mobile) {
        std::cerr << "ajar run: --hold-base: the robot of " << world_path << " has no mobile base\n";
        return kExitUsage;
      }
      world.params.mobile->base.enabled = false;
    }
    if (list->parsed()) {
      for (const auto& m : world.mechanisms)
        std::printf("%s %s\n", m.name.c_str(), ajar::config::ToString(m.type));
      return 0;
    }
    if (!random_seed.empty()) {
      const std::optional<std::uint64_t> seed = ajar::scenario::ParseSeed(random_seed);
      if (!seed) {
        std::cerr << "ajar run: --random-mechanism: expected a seed of decimal digits in [0, "
                     "18446744073709551615], got '"
                  << random_seed << "'\n";
        return kExitUsage;
      }
      const ajar::scenario::RandomMechanismRanges ranges = ajar::scenario::ShippedRandomMechanismRanges();
      const ajar::scenario::RandomMechanism drawn = ajar::scenario::DrawRandomMechanism(*seed, ranges, world);
      if (describe) {
        std::cout << ajar::scenario::DescribeRanges(ranges) << ajar::scenario::DescribeMechanism(drawn);
        return 0;
      }
      if (!start_usable()) return kExitUsage;
      const ajar::config::WorldSpec drawn_world = ajar::scenario::RandomMechanismWorld(world, drawn);
      if (trace) {
        trace->Describe(drawn_world, 0, options);
        trace->DescribeExtra("random_mechanism_seed", std::to_string(*seed));
      }
      const ajar::sim::EpisodeResult result = ajar::sim::RunEpisode(drawn_world, 0, options);
      if (trace) trace->Finish(result);
      if (json) {
        std::cout << ajar::bench::ToJson(result).dump() << "\n";
      } else {
        std::printf("random mechanism %s: %s, %s\n", drawn.spec.name.c_str(),
                    ajar::scenario::ToString(drawn.kind), drawn.variant.c_str());
        PrintSummary(result);
      }
      return 0;
    }
    int index = 0;
    if (!mechanism_name.empty()) {
      const auto found = world.FindMechanism(mechanism_name);
      if (!found) {
        std::cerr << "ajar run: " << ajar::bench::NoSuchMechanism(world_path, mechanism_name) << "\n";
        return kExitUsage;
      }
      index = *found;
    }
    if (!start_usable()) return kExitUsage;
    if (trace) trace->Describe(world, index, options);
    const ajar::sim::EpisodeResult result = ajar::sim::RunEpisode(world, index, options);
    if (trace) trace->Finish(result);
    if (json) std::cout << ajar::bench::ToJson(result).dump() << "\n";
    else PrintSummary(result);
    return 0;
  } catch (const ajar::ConfigError& e) {  // a URDF's too (geometry::ModelError)
    std::cerr << "ajar: " << e.what() << "\n";
    return kExitInputError;
  } catch (const std::runtime_error& e) {  // an output file that cannot be written
    std::cerr << "ajar: " << e.what() << "\n";
    return kExitInputError;
  }
}
