#pragma once
// A benchmark suite (format: bench/suites/README.md): groups of episodes, each the cross product of
// one world's mechanisms (named, or random ones drawn by seed), controllers, parameter settings and
// seeds; seed k perturbs the mechanism's physical parameters. LoadSuite reads and checks the whole
// suite before anything runs (every override through the parameter file's own reader, every
// controller against its robot, every random mechanism drawn), then numbers the episodes 0..M-1 in
// one fixed order. Nothing about an episode depends on which shard or thread runs it.
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "ajar/config/world_spec.h"
#include "ajar/scenario/random_mechanism.h"
#include "ajar/sim/episode.h"
#include "suite_inputs.h"

namespace ajar::bench {

/// The JSON lines' layout; bump it when a field changes meaning, type or goes
/// (bench/suites/README.md). 2: the seeds are strings of decimal digits (1 wrote them as numbers,
/// which readers in double precision round above 2^53).
inline constexpr int kEpisodeSchemaVersion = 2;

/// Relative half-widths of the uniform perturbation of a mechanism's physical parameters: each is
/// multiplied by 1 + r (2u - 1), u uniform in [0, 1), so 0.2 is +-20 %. 0 leaves it as it is.
struct PerturbRanges {
  double mass =
      0;  ///< the moving body's mass and inertia tensor alike (same shape, density scaled)
  double damping = 0;
  double friction = 0;
  double spring = 0;    ///< spring stiffness
  double preload = 0;   ///< spring preload
};

/// The physical parameters an episode's mechanism ran with (SI; N m and rad, or N and m, by joint).
struct MechanismValues {
  double mass_kg = 0;
  double damping = 0;
  double friction = 0;
  double spring_stiffness = 0;
  double spring_preload = 0;
};

/// One value of the parameter grid: a dotted path into the parameter file and its YAML scalar.
struct ParamOverride {
  std::string path;   ///< "joint.kappa_d_N_per_s"
  std::string value;  ///< as written in the suite: "100", "near_limits", "false"
};

/// One point of a group's parameter grid and the parameter set it makes.
struct ParamSetting {
  std::vector<ParamOverride> overrides;  ///< in the suite's order; empty: the file as it is
  config::ParameterFile params;
};

/// A mechanism of a group and the world it runs in (for a random mechanism, its own world:
/// scenario::RandomMechanismWorld).
struct SuiteMechanism {
  std::string name;
  std::shared_ptr<const config::WorldSpec> world;
  int index = 0;  ///< in world->mechanisms
  /// A random mechanism's draw (its kind, variant and drawn values, for the JSON lines); null for
  /// a world's own mechanism.
  std::shared_ptr<const scenario::RandomMechanism> random;
  /// The ranges file it was drawn from, absolute; empty: the shipped ranges (or a world's own).
  std::string random_ranges_path;
};

struct SuiteGroup {
  std::string name;
  std::string world;  ///< the world file as the suite names it (relative to the suite file)
  std::string params;  ///< `params:` resolved against the suite file; empty: the world's own
  std::vector<SuiteMechanism> mechanisms;
  std::vector<robot::ControllerKind> controllers;
  /// Where its episodes start (`start:`, default grasped: the figures of the shipped suites are
  /// for the hand on the handle).
  sim::EpisodeStart start = sim::EpisodeStart::kGrasped;
  std::vector<ParamSetting>
      settings;  ///< the grid's cross product; one empty setting without a grid
  std::vector<std::uint64_t> seeds;
  PerturbRanges perturb;
};

/// One episode of the expansion.
struct SuiteEpisode {
  long id = 0;
  int group = 0;      ///< index into Suite::groups
  int mechanism = 0;  ///< index into the group's mechanisms
  int setting = 0;    ///< index into the group's settings
  robot::ControllerKind controller = robot::ControllerKind::kJoint;
  std::uint64_t seed = 0;
  /// The stream the seed's perturbation is drawn from: a stable hash of (group index, world as
  /// written, mechanism name, seed). The same for every controller and setting of the group, so
  /// they are compared on the same perturbed mechanisms.
  std::uint64_t stream = 0;
  /// The episode's sensor noise seed (sim::EpisodeOptions::seed, `ajar run --seed`): a hash of the
  /// same key, apart from `stream` so that noise and perturbation are not the same draws.
  std::uint64_t sensor_seed = 0;
  MechanismValues values;  ///< the perturbed mechanism
};

struct Suite {
  std::string path;
  std::string name;
  /// 16 hex digits identifying the episodes: a hash of the expansion (every episode's group,
  /// world, mechanism, controller, overrides, seed and perturbed values), of ajar's version and
  /// the JSON lines' schema version, and of the bytes of every file in `inputs`. `--resume`
  /// refuses an output file with another hash.
  std::string hash;
  /// Every file the episodes read (CollectInputFiles from the worlds, parameter and ranges files
  /// and the robots' URDFs), with its bytes' hash.
  std::vector<InputFile> inputs;
  std::vector<SuiteGroup> groups;
  std::vector<SuiteEpisode> episodes;  ///< episodes[i].id == i
  /// `ajar bench --controller-plugin`: the controller every episode runs instead of its group's
  /// (UseController); nullopt: the groups' own.
  std::optional<robot::ControllerFactory> custom_controller;
};

/// Reads, checks and expands a suite file. Throws ConfigError naming the suite file, the
/// line and the field (and, for a parameter override, the parameter reader's objection), or the
/// world file's own error.
Suite LoadSuite(const std::string& path);

/// The world episode `e` runs in (its group's world or random mechanism's, with its setting's
/// parameters and its perturbed mechanism), and the mechanism's index in it.
std::pair<config::WorldSpec, int> EpisodeWorld(const Suite& suite, const SuiteEpisode& e);

/// Makes every episode of `suite` run `controller` (a plugin's, robot::LoadControllerPlugin) in
/// place of its group's law, and changes the suite's hash with the controller's name (so --resume
/// never mixes its episodes with the built-in law's). Throws ConfigError naming the suite file
/// and the group when a group lists more than one controller: the plugin would run twice.
void UseController(Suite* suite, robot::ControllerFactory controller);

/// The name of the controller episode `e` runs: the custom one's, or its group's law's.
std::string EpisodeControllerName(const Suite& suite, const SuiteEpisode& e);

/// Runs episode `e` (wall-clock fields aside, the same result on every run and thread).
/// An episode that throws (it cannot run at all) comes back as a failed result whose reason is
/// "error: <what>", so a sweep never aborts on one episode.
sim::EpisodeResult RunSuiteEpisode(const Suite& suite, const SuiteEpisode& e);

/// The result of episode `e` when it did not run to its end: not a success, `reason`, nothing
/// measured (an episode that threw, or crashed in its own process).
sim::EpisodeResult FailedEpisodeResult(const Suite& suite, const SuiteEpisode& e,
                                       std::string reason);

/// Applies grid overrides (a dotted path and its YAML scalar each, as a suite's `grid:` or
/// `ajar run --set` gives them) to the parameter file `world.params_path` and reads it again,
/// checked as the file itself (at the world's time step). Throws ConfigError with the parameter
/// reader's objection, naming the file "<params> with <path> = <value>, ...".
config::ParameterFile ParamsWithOverrides(const config::WorldSpec& world,
                                          const std::vector<ParamOverride>& overrides);

/// Sets a mechanism's physical parameters to `values` as a suite's perturbation does (the mass
/// scales the inertia tensor with it: the same body, denser or lighter).
void SetMechanismValues(const MechanismValues& values, config::MechanismSpec* mechanism);

/// The perturbation of `nominal` by `ranges` drawn from `stream` (scenario::PortableRandom; the five
/// factors are drawn in the order of PerturbRanges whatever their ranges).
MechanismValues Perturb(const MechanismValues& nominal, const PerturbRanges& ranges,
                        std::uint64_t stream);

/// 64-bit FNV-1a: stable across machines and builds, unlike std::hash.
std::uint64_t StableHash(const std::string& bytes);

}  // namespace ajar::bench
