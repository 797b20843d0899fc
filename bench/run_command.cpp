#include "run_command.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <optional>

#include "ajar/config/world_file.h"
#include "ajar/robot/builtin_controllers.h"
#include "ajar/robot/controller_plugin.h"
#include "ajar/robot/robot_model.h"
#include "ajar/scenario/random_mechanism.h"
#include "cli_conventions.h"
#include "result_json.h"
#include "suite.h"

namespace ajar::bench {
namespace {

void PrintSummary(const sim::EpisodeResult& r) {
  const bool rad = r.opening_unit == "rad";
  const double scale = rad ? 180.0 / M_PI : 1.0;
  const char* unit = rad ? "deg" : "m";
  std::printf("%s: %s on '%s' with the %s controller (%s)\n", r.success ? "SUCCESS" : "FAILED",
              r.success ? "opened" : "did not open", r.mechanism.c_str(), r.controller.c_str(),
              r.reason.c_str());
  std::printf("  opening %.3f of %.3f %s in %.3f s simulated (%.3f s wall, %.0fx real time)\n",
              r.opening * scale, r.target * scale, unit, r.time_s, r.wall_time_s,
              r.wall_time_s > 0 ? r.sim_time_s / r.wall_time_s : 0.0);
  std::printf("  peak handle force %.1f N, 99th percentile %.1f N, ", r.peak_force_N, r.p99_force_N);
  if (r.force_above_limit_share)
    std::printf("above the controller's limit in %.2f%% of the steps\n",
                100.0 * *r.force_above_limit_share);
  else
    std::printf("no force limit stated by the controller\n");
  std::printf("  force across the motion %.1f%% (mean %.2f N), estimate error at most %.2f deg\n",
              100.0 * r.perp_force_ratio, r.mean_perp_force_N, r.max_estimate_error_deg);
  if (r.approached)
    std::printf("  approach from home: planned in %.1f ms (clearance %.3f m), %.3f s simulated "
                "until the hand-over\n",
                r.plan_time_ms, r.path_clearance_m, r.approach_time_s);
  if (r.has_base)
    std::printf("  base travelled %.3f m and turned %.1f deg; arm at least %.3f m from the base, "
                "%.3f m from its critical zone\n",
                r.base_travel_m, r.base_rotation_deg, r.min_arm_base_distance_m,
                r.min_arm_zone_distance_m);
  if (!r.stiffness_bound.empty()) std::printf("  note: %s\n", r.stiffness_bound.c_str());
}

}  // namespace

RunCommand::RunCommand(CLI::App* app) : world_path_(AJAR_DEFAULT_WORLD) {
  run_ =
      app->add_subcommand("run", "Run one episode (from the robot's home unless --start grasped)");
  run_->add_option("--world", world_path_, "World file (YAML)")->check(CLI::ExistingFile);
  CLI::Option* mechanism_option = run_->add_option(
      "--mechanism", mechanism_name_, "Mechanism of the world (default: the first)");
  CLI::Option* random_option =
      run_->add_option("--random-mechanism", random_seed_,
                       "Draw a mechanism from this seed (0 .. 2^64-1) and run it with the world's "
                       "robot alone (worlds/README.md, \"Random mechanisms\")")
          ->excludes(mechanism_option);
  run_->add_option("--random-ranges", random_ranges_path_,
                   "With --random-mechanism: draw from this ranges file (worlds/README.md, \"The "
                   "ranges file\") instead of the shipped worlds/random_mechanisms.yaml")
      ->check(CLI::ExistingFile)
      ->needs(random_option);
  run_->add_option("--controller", controller_name_,
                   "Set-point law: joint (eqs. 6-7) or follow (the baseline) for a torque-"
                   "controlled arm, cartesian (eqs. 4-5 under admittance) for the mobile "
                   "manipulator; default: the robot's own")
      ->check(CLI::IsMember({"joint", "follow", "cartesian"}));
  run_->add_option("--start", start_name_,
                   "Where the episode starts: home (robot.home_deg; plan the approach, reach the "
                   "handle, grasp it; the default) or grasped (the hand on the handle)")
      ->check(CLI::IsMember({"home", "grasped"}));
  run_->add_option("--controller-plugin", controller_plugin_,
                   "Run the controller of this shared library (ajar/robot/controller_plugin.h) "
                   "instead of a built-in law")
      ->check(CLI::ExistingFile)
      ->excludes("--controller");
  run_->add_flag("--hold-base", hold_base_,
                 "Mobile manipulator: the base holds still (the arm alone; Sec. 2.3 switched off)");
  run_->add_option("--params", params_path_, "Controller parameter file (default: the world's)")
      ->check(CLI::ExistingFile);
  run_->add_option("--set", overrides_,
                   "Override a value of the parameter file, as a suite's grid does: "
                   "PATH=VALUE with a dotted path (joint.kappa_d_N_per_s=300); repeatable")
      ->type_name("PATH=VALUE");
  run_->add_option("--perturbed", perturbed_,
                   "Set the mechanism's mass_kg, damping, friction, spring_stiffness or "
                   "spring_preload (SI, as a sweep's JSON line's 'perturbed'; the mass scales the "
                   "inertia with it); repeatable")
      ->type_name("KEY=VALUE");
  run_->add_option("--faults", faults_path_,
                   "Sensor and actuator faults (a file with a 'faults:' section, e.g. "
                   "worlds/faults/realistic.yaml), replacing the parameter file's")
      ->check(CLI::ExistingFile);
  run_->add_option("--seed", noise_seed_, "Seed of the sensor noise (default 0)");
  run_->add_option("--trace", trace_path_,
                   "Write one CSV row per simulated step to this file (columns: "
                   "ajar/sim/trace_writer.h)");
  CLI::Option* json_option = run_->add_flag("--json", json_, "Print the result as one JSON object");
  run_->add_flag("--describe", describe_,
                 "With --random-mechanism: print the ranges and the drawn mechanism (world-file "
                 "YAML) instead of running")
      ->needs(random_option)
      ->excludes(json_option);
}

bool RunCommand::MakeOptions(const config::WorldSpec& world, sim::EpisodeOptions* options) const {
  if (!controller_name_.empty()) {
    options->controller = *robot::ControllerKindFromString(controller_name_);
    const std::string mismatch = sim::ControllerMismatch(world, *options->controller);
    if (!mismatch.empty()) {
      std::cerr << "ajar run: --controller: " << mismatch << "\n";
      return false;
    }
  }
  if (!controller_plugin_.empty()) {  // one that cannot be used: the episode says why
    std::string load_error;
    options->custom_controller =
        robot::LoadControllerPluginOrFailing(controller_plugin_, &load_error);
    if (!load_error.empty()) std::cerr << "ajar run: " << load_error << "\n";
  }
  options->seed = noise_seed_;
  options->start = *sim::EpisodeStartFromString(start_name_);
  return true;
}

bool RunCommand::HoldBase(config::WorldSpec* world) const {
  if (!hold_base_) return true;
  if (!world->robot.mobile_base || !world->params.mobile) {
    std::cerr << "ajar run: --hold-base: the robot of " << world_path_ << " has no mobile base\n";
    return false;
  }
  world->params.mobile->base.enabled = false;
  return true;
}

bool RunCommand::ApplySettings(config::WorldSpec* world) const {
  std::vector<ParamOverride> overrides;
  for (const std::string& text : overrides_) {
    const std::size_t eq = text.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == text.size()) {
      std::cerr << "ajar run: --set: expected PATH=VALUE (joint.kappa_d_N_per_s=300), got '"
                << text << "'\n";
      return false;
    }
    overrides.push_back({text.substr(0, eq), text.substr(eq + 1)});
  }
  if (!overrides.empty()) {
    try {
      world->params = ParamsWithOverrides(*world, overrides);
    } catch (const ConfigError& e) {
      std::cerr << "ajar run: --set: " << e.what() << "\n";
      return false;
    }
  }
  if (!faults_path_.empty()) world->params.faults = config::LoadFaultsFile(faults_path_);
  return HoldBase(world);
}

bool RunCommand::ApplyPerturbed(config::WorldSpec* world, int index) const {
  if (perturbed_.empty()) return true;
  config::MechanismSpec& m = world->mechanisms.at(static_cast<std::size_t>(index));
  MechanismValues v{m.inertial.mass_kg, m.damping, m.friction, m.spring_stiffness,
                    m.spring_preload};
  const std::pair<const char*, double*> keys[] = {{"mass_kg", &v.mass_kg},
                                                  {"damping", &v.damping},
                                                  {"friction", &v.friction},
                                                  {"spring_stiffness", &v.spring_stiffness},
                                                  {"spring_preload", &v.spring_preload}};
  for (const std::string& text : perturbed_) {
    const std::size_t eq = text.find('=');
    double* target = nullptr;
    for (const auto& [key, value] : keys)
      if (eq != std::string::npos && text.compare(0, eq, key) == 0 && eq == std::strlen(key))
        target = value;
    char* end = nullptr;
    const double number =
        eq == std::string::npos ? 0 : std::strtod(text.c_str() + eq + 1, &end);
    const bool finite = end != nullptr && end != text.c_str() + eq + 1 && *end == '\0' &&
                        std::isfinite(number) && number >= 0;
    if (target == nullptr || !finite || (target == &v.mass_kg && number <= 0)) {
      std::cerr << "ajar run: --perturbed: expected KEY=VALUE with KEY one of mass_kg, damping, "
                   "friction, spring_stiffness, spring_preload and a number >= 0 (a mass > 0), "
                   "got '"
                << text << "'\n";
      return false;
    }
    *target = number;
  }
  SetMechanismValues(v, &m);
  return true;
}

bool RunCommand::StartUsable(const config::WorldSpec& world,
                             const sim::EpisodeOptions& options) const {
  if (options.start != sim::EpisodeStart::kHome || world.robot.home_rad) return true;
  std::cerr << "ajar run: --start home (the default): the robot of " << world_path_
            << " has no robot.home_deg; pass --start grasped to start with the hand on the "
               "handle\n";
  return false;
}

void RunCommand::RunAndPrint(const config::WorldSpec& world, int index,
                             const sim::EpisodeOptions& options, sim::TraceWriter* trace,
                             const std::string& heading) const {
  const sim::EpisodeResult result = sim::RunEpisode(world, index, options);
  if (trace != nullptr) trace->Finish(result);
  if (json_) {
    std::cout << ToJson(result).dump() << "\n";
    return;
  }
  std::fputs(heading.c_str(), stdout);
  PrintSummary(result);
}

int RunCommand::RunRandom(const config::WorldSpec& world, sim::EpisodeOptions options,
                          sim::TraceWriter* trace) const {
  const std::optional<std::uint64_t> seed = scenario::ParseSeed(random_seed_);
  if (!seed) {
    std::cerr << "ajar run: --random-mechanism: expected a seed of decimal digits in [0, "
                 "18446744073709551615], got '"
              << random_seed_ << "'\n";
    return kExitUsage;
  }
  const scenario::RandomMechanismRanges ranges =
      random_ranges_path_.empty() ? scenario::ShippedRandomMechanismRanges()
                                  : scenario::LoadRandomMechanismRanges(random_ranges_path_);
  const scenario::RandomMechanism drawn = scenario::DrawRandomMechanism(*seed, ranges, world);
  if (describe_) {
    std::cout << scenario::DescribeRanges(ranges) << scenario::DescribeMechanism(drawn);
    return 0;
  }
  if (!StartUsable(world, options)) return kExitUsage;
  config::WorldSpec drawn_world = scenario::RandomMechanismWorld(world, drawn);
  if (!ApplySettings(&drawn_world) || !ApplyPerturbed(&drawn_world, 0)) return kExitUsage;
  if (trace != nullptr) {
    trace->Describe(drawn_world, 0, options);
    trace->DescribeExtra("random_mechanism_seed", std::to_string(*seed));
    // Absolute, as the trace's other paths: `ajar replay` draws the mechanism again from it.
    if (!random_ranges_path_.empty())
      trace->DescribeExtra(
          "random_ranges",
          std::filesystem::absolute(random_ranges_path_).lexically_normal().string());
  }
  RunAndPrint(drawn_world, 0, options, trace,
              "random mechanism " + drawn.spec.name + ": " + scenario::ToString(drawn.kind) +
                  ", " + drawn.variant + "\n");
  return 0;
}

int RunCommand::Run() const {
  config::WorldSpec world = config::LoadWorldFile(world_path_, params_path_);
  sim::EpisodeOptions options;
  if (!MakeOptions(world, &options)) return kExitUsage;
  std::unique_ptr<sim::TraceWriter> trace;
  if (!trace_path_.empty()) {
    trace = std::make_unique<sim::TraceWriter>(trace_path_,
                                               robot::LoadRobotChain(world.robot).num_joints());
    options.observer = [&trace](const sim::StepSample& sample) { trace->Write(sample); };
  }
  // A random mechanism is drawn for the parameter file as it is (as a suite draws it), and the
  // settings are applied to the world it runs in.
  if (!random_seed_.empty()) return RunRandom(world, options, trace.get());
  if (!ApplySettings(&world)) return kExitUsage;
  const std::optional<int> index = MechanismIndex(world, world_path_, mechanism_name_, "ajar run");
  if (!index) return kExitUsage;
  if (!ApplyPerturbed(&world, *index)) return kExitUsage;
  if (!StartUsable(world, options)) return kExitUsage;
  if (trace) trace->Describe(world, *index, options);
  RunAndPrint(world, *index, options, trace.get(), "");
  return 0;
}

ListCommand::ListCommand(CLI::App* app) : world_path_(AJAR_DEFAULT_WORLD) {
  list_ = app->add_subcommand("list", "List the mechanisms of a world, one a line");
  list_->add_option("--world", world_path_, "World file (YAML)")->check(CLI::ExistingFile);
}

int ListCommand::Run() const {
  const config::WorldSpec world = config::LoadWorldFile(world_path_);
  for (const config::MechanismSpec& m : world.mechanisms)
    std::printf("%s %s\n", m.name.c_str(), config::ToString(m.type));
  return 0;
}

}  // namespace ajar::bench
