#include "suite.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <system_error>
#include <thread>

#include "ajar/config/world_file.h"
#include "ajar/config/yaml_reader.h"
#include "ajar/geometry/kinematic_chain.h"
#include "ajar/robot/builtin_controllers.h"
#include "ajar/scenario/random_mechanism.h"

namespace ajar::bench {
namespace {

using config::YamlMap;
using config::YamlValue;

constexpr int kMaxSeedCount = 1000000;
constexpr int kMaxRandomMechanisms = 100000;
constexpr double kMaxPerturb = 0.9;  // a factor stays >= 0.1: a mass never reaches zero
constexpr double kMaxEpisodes = 1e8;

// A name that can stand in a file name (the default output is bench-<suite name>.jsonl).
bool IsPlainName(const std::string& name) {
  for (char c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.')
      return false;
  return !name.empty() && name[0] != '.';
}

// Sets `path` (dotted) in the parameter tree to `value`, making the sections it names; the
// parameter reader then rejects whatever the file format does not know.
void SetParam(YAML::Node map, const std::vector<std::string>& parts, std::size_t i,
              const YamlValue& value) {
  if (i + 1 == parts.size()) {
    map[parts[i]] = YAML::Clone(value.node());
    return;
  }
  if (!map[parts[i]]) map[parts[i]] = YAML::Node(YAML::NodeType::Map);
  YAML::Node child = map[parts[i]];
  if (!child.IsMap()) {
    std::string prefix;
    for (std::size_t k = 0; k <= i; ++k) prefix += (k ? "." : "") + parts[k];
    value.Fail(ConfigProblem{"", "", "a value of the parameter file",
                             "'" + prefix + "' is a value in the parameter file, not a section"});
  }
  SetParam(child, parts, i + 1, value);
}

std::vector<std::string> SplitPath(const std::string& path, const YamlValue& field) {
  const ConfigProblem not_a_path{"", path, "a dotted parameter path like 'joint.kappa_d_N_per_s'",
                                 "expected a dotted parameter path like 'joint.kappa_d_N_per_s'"};
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(path);
  while (std::getline(in, part, '.')) {
    if (part.empty()) field.Fail(not_a_path);
    parts.push_back(part);
  }
  if (parts.empty() || path.back() == '.') field.Fail(not_a_path);
  return parts;
}

// One grid value: where it stands in the suite and what it sets.
struct GridValue {
  YamlValue field;
  std::vector<std::string> parts;
  ParamOverride override_;
};

// Reads the parameter file with `values` applied, checked exactly as the file itself is
// (config::LoadParamsFromYaml, at the world's time step); a rejection names `blame`, with the
// parameter reader's own words.
config::ParameterFile ParamsWith(const YAML::Node& params_file, const config::WorldSpec& world,
                                 const std::vector<const GridValue*>& values,
                                 const YamlValue& blame) {
  YAML::Node tree = YAML::Clone(params_file);
  std::string with;
  for (const GridValue* v : values) {
    SetParam(tree, v->parts, 0, v->field);
    with += (with.empty() ? "" : ", ") + v->override_.path + " = " + v->override_.value;
  }
  YAML::Emitter out;
  out << tree;
  const std::string source = world.params_path + " with " + with;
  try {
    return config::LoadParamsFromYaml(out.c_str(), source, world.time_step_s);
  } catch (const ConfigError& e) {
    // The line of text the suite made is no use to its reader: where the value stands is.
    const std::string why = e.file() == source ? e.message() : e.what();
    blame.Fail(ConfigProblem{"", "", e.expected(),
                             "the parameter file " + world.params_path + " with " + with +
                                 " is rejected: " + why});
  }
}

// The grid's cross product (the last path varies fastest), each point checked.
std::vector<ParamSetting> ReadGrid(std::optional<YamlValue> grid, const config::WorldSpec& world) {
  if (!grid) return {ParamSetting{{}, world.params}};
  const YAML::Node params_file = YAML::Load(ReadFileBytes(world.params_path));
  std::vector<std::vector<GridValue>> axes;
  YamlMap map = grid->Map();
  for (auto& [path, field] : map.Entries()) {
    const std::vector<std::string> parts = SplitPath(path, field);
    std::vector<GridValue> axis;
    for (const YamlValue& item : field.IsList() ? field.Items() : std::vector<YamlValue>{field}) {
      const std::string value = item.Scalar("a parameter value");
      for (const GridValue& earlier : axis)
        if (earlier.override_.value == value)
          item.Fail(ConfigProblem{"", "", "a value not given before", "value given twice"});
      axis.push_back(GridValue{item, parts, ParamOverride{path, value}});
      // Each value alone first, so that a bad one is named where it stands.
      ParamsWith(params_file, world, {&axis.back()}, item);
    }
    axes.push_back(std::move(axis));
  }
  map.Finish();
  if (axes.empty())
    grid->Fail(ConfigProblem{"", "", "at least one parameter path",
                             "expected at least one parameter path"});

  std::vector<ParamSetting> settings;
  std::vector<std::size_t> at(axes.size(), 0);
  for (;;) {
    std::vector<const GridValue*> values;
    ParamSetting s;
    for (std::size_t a = 0; a < axes.size(); ++a) {
      values.push_back(&axes[a][at[a]]);
      s.overrides.push_back(axes[a][at[a]].override_);
    }
    s.params = ParamsWith(params_file, world, values, *grid);
    settings.push_back(std::move(s));
    std::size_t a = axes.size();
    while (a > 0 && ++at[a - 1] == axes[a - 1].size()) at[--a] = 0;
    if (a == 0) return settings;
  }
}

// `mechanisms`: 'all' or a list of the world's mechanism names.
std::vector<SuiteMechanism> ReadNamedMechanisms(
    const YamlValue& f, const std::shared_ptr<const config::WorldSpec>& world,
    const std::string& world_path) {
  std::vector<SuiteMechanism> out;
  if (f.IsScalar() && f.node().Scalar() == "all") {
    for (std::size_t i = 0; i < world->mechanisms.size(); ++i)
      out.push_back({world->mechanisms[i].name, world, static_cast<int>(i), nullptr, ""});
    return out;
  }
  const std::string expected = "'all' or a list of mechanism names";
  if (f.IsScalar())
    f.Fail(ConfigProblem{"", "", expected,
                         "expected " + expected + ", got '" + f.node().Scalar() + "'"});
  for (const YamlValue& item : f.Items()) {
    const std::string name = item.String();
    const std::optional<int> index = world->FindMechanism(name);
    if (!index) {
      std::string names;
      for (const auto& m : world->mechanisms) names += (names.empty() ? "" : ", ") + m.name;
      item.Fail(ConfigProblem{
          "", "", "one of " + names,
          "world " + world_path + " has no mechanism '" + name + "' (it has: " + names + ")"});
    }
    for (const SuiteMechanism& earlier : out)
      if (earlier.name == name)
        item.Fail(ConfigProblem{"", "", "a mechanism not given before",
                                "mechanism '" + name + "' given twice"});
    out.push_back({name, world, *index, nullptr, ""});
  }
  return out;
}

// `random_mechanisms: {first_seed, count}`: each drawn once, into a world of its own.
std::vector<SuiteMechanism> ReadRandomMechanisms(YamlMap r, const config::WorldSpec& world,
                                                 const scenario::RandomMechanismRanges& ranges,
                                                 const std::string& ranges_path) {
  const std::uint64_t first = r.Seed("first_seed");
  const int count = r.Integer("count", 1, kMaxRandomMechanisms);
  r.Finish();
  if (first > std::numeric_limits<std::uint64_t>::max() - static_cast<std::uint64_t>(count - 1))
    r.Fail(ConfigProblem{"first_seed", "", "first_seed + count - 1 at most 2^64 - 1",
                         "first_seed + count - 1 is beyond 2^64 - 1"});
  // Each seed's draw stands alone, and its reach checks (IK) are most of loading a suite of many
  // (12.5 s for 1000 on one core): they are drawn on every core, kept in seed order, and the
  // first seed that fails is the one reported, as drawn one by one.
  const auto size = static_cast<std::size_t>(count);
  std::vector<SuiteMechanism> out(size);
  std::vector<std::string> failure(size);
  std::atomic<std::size_t> next{0};
  const auto draw = [&] {
    for (std::size_t k = next++; k < size; k = next++) {
      try {
        auto drawn = std::make_shared<const scenario::RandomMechanism>(
            scenario::DrawRandomMechanism(first + k, ranges, world));
        out[k] = {drawn->spec.name,
                  std::make_shared<const config::WorldSpec>(
                      scenario::RandomMechanismWorld(world, *drawn)),
                  0, drawn, ranges_path};
      } catch (const std::exception& e) {  // ConfigError: nothing drawn passes (or the model's)
        failure[k] = e.what();
      }
    }
  };
  const std::size_t threads =
      std::clamp<std::size_t>(std::thread::hardware_concurrency(), 1, size);
  std::vector<std::thread> pool;
  try {
    for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(draw);
  } catch (const std::system_error&) {  // no more threads to be had: the others draw the rest
  }
  draw();
  for (std::thread& t : pool) t.join();
  for (std::size_t k = 0; k < size; ++k)
    if (!out[k].random)
      r.FailHere("random mechanism of seed " + std::to_string(first + k) + ": " + failure[k]);
  return out;
}

// The ranges a group's random mechanisms are drawn from: its `random_ranges` file (relative to the
// suite) or the shipped one. Its path goes into *files_read (the suite's hash covers its text).
// *given_path is the file's absolute path, empty for the shipped one.
scenario::RandomMechanismRanges ReadRanges(YamlMap& g, const std::string& suite_path,
                                           std::vector<std::string>* files_read,
                                           std::string* given_path) {
  const std::optional<YamlValue> field = g.Find("random_ranges");
  if (!field) {
    files_read->push_back(scenario::ShippedRandomMechanismRangesPath());
    return scenario::ShippedRandomMechanismRanges();
  }
  const std::string path = config::ResolvePath(suite_path, field->String());
  try {
    scenario::RandomMechanismRanges ranges = scenario::LoadRandomMechanismRanges(path);
    files_read->push_back(path);
    *given_path = std::filesystem::absolute(path).lexically_normal().string();
    return ranges;
  } catch (const ConfigError& e) {
    field->Fail(e.what());
  }
}

std::vector<SuiteMechanism> ReadMechanisms(YamlMap& g,
                                           const std::shared_ptr<const config::WorldSpec>& world,
                                           const std::string& world_path,
                                           const std::string& suite_path,
                                           std::vector<std::string>* files_read) {
  const bool named = g.Has("mechanisms"), random = g.Has("random_mechanisms");
  if (named == random)
    g.FailHere("give exactly one of 'mechanisms' (names or 'all') and 'random_mechanisms'");
  if (named && g.Has("random_ranges"))
    g.Fail("random_ranges", "is for a group of 'random_mechanisms'");
  if (named) return ReadNamedMechanisms(g.Value("mechanisms"), world, world_path);
  std::string ranges_path;
  const scenario::RandomMechanismRanges ranges = ReadRanges(g, suite_path, files_read, &ranges_path);
  return ReadRandomMechanisms(g.Map("random_mechanisms"), *world, ranges, ranges_path);
}

std::vector<robot::ControllerKind> ReadControllers(std::optional<YamlValue> f,
                                                   const config::WorldSpec& world) {
  if (!f) return {robot::DefaultController(world.robot)};
  std::vector<robot::ControllerKind> out;
  for (const YamlValue& item : f->Items()) {
    const std::string name = item.String();
    const std::optional<robot::ControllerKind> kind = robot::ControllerKindFromString(name);
    if (!kind)
      item.Fail(ConfigProblem{"", "", "joint, follow or cartesian",
                              "expected joint, follow or cartesian, got '" + name + "'"});
    const std::string mismatch = sim::ControllerMismatch(world, *kind);
    if (!mismatch.empty())
      item.Fail(ConfigProblem{"", "", "a controller the robot can run", mismatch});
    for (robot::ControllerKind earlier : out)
      if (earlier == *kind)
        item.Fail(ConfigProblem{"", "", "a controller not given before",
                                "controller '" + name + "' given twice"});
    out.push_back(*kind);
  }
  return out;
}

// `seeds`: a count (seeds 0..count-1) or a list of seeds.
std::vector<std::uint64_t> ReadSeeds(const YamlValue& f) {
  std::vector<std::uint64_t> seeds;
  if (f.IsScalar()) {
    const int count = f.Integer(1, kMaxSeedCount);
    for (int k = 0; k < count; ++k) seeds.push_back(static_cast<std::uint64_t>(k));
    return seeds;
  }
  for (const YamlValue& item : f.Items()) {
    const std::uint64_t seed = item.Seed();
    for (std::uint64_t earlier : seeds)
      if (earlier == seed)
        item.Fail(ConfigProblem{"", "", "a seed not given before",
                                "seed " + item.node().Scalar() + " given twice"});
    seeds.push_back(seed);
  }
  return seeds;
}

PerturbRanges ReadPerturb(std::optional<YamlValue> f) {
  PerturbRanges p;
  if (!f) return p;
  YamlMap m = f->Map();
  const auto read = [&m](const char* key, double* value) {
    if (const std::optional<YamlValue> field = m.Find(key)) *value = field->Number(0, kMaxPerturb);
  };
  read("mass", &p.mass);
  read("damping", &p.damping);
  read("friction", &p.friction);
  read("spring", &p.spring);
  read("preload", &p.preload);
  m.Finish();
  return p;
}

MechanismValues Nominal(const config::MechanismSpec& m) {
  return {m.inertial.mass_kg, m.damping, m.friction, m.spring_stiffness, m.spring_preload};
}

// `start`: grasped (the default) or home, which needs the world, its parameters and the group's
// mechanisms to allow it.
sim::EpisodeStart ReadStart(const YamlValue& start, const config::WorldSpec& world,
                            const SuiteGroup& group) {
  const std::string name = start.String();
  const std::optional<sim::EpisodeStart> kind = sim::EpisodeStartFromString(name);
  if (!kind)
    start.Fail(ConfigProblem{"", "", "'grasped' or 'home'",
                             "expected 'grasped' or 'home', got '" + name + "'"});
  if (*kind != sim::EpisodeStart::kHome) return *kind;
  const auto refuse = [&start](const std::string& why) {
    start.Fail(ConfigProblem{"", "", "a world that can start from home", why});
  };
  if (!world.robot.home_rad)
    refuse("'home' needs the world's robot.home_deg (" + world.path + " has none)");
  if (world.robot.mobile_base && !world.params.mobile)
    refuse("'home' of a mobile robot needs the parameter file's 'mobile' section (its critical "
           "zone; " + world.params_path + " has none)");
  if (!world.params.approach)
    refuse("'home' needs the parameter file's 'approach' section (" + world.params_path +
           " has none)");
  if (group.mechanisms.front().world.get() != &world)
    refuse("'home' is for a world's own mechanisms, not random ones (they stand alone)");
  return *kind;
}

SuiteGroup ReadGroup(YamlMap g, const std::string& suite_path,
                     std::vector<std::string>* files_read) {
  SuiteGroup group;
  group.name = g.String("name");
  const YamlValue world_field = g.Value("world");
  group.world = world_field.String();
  std::string params_path;
  if (const std::optional<YamlValue> p = g.Find("params"))
    params_path = config::ResolvePath(suite_path, p->String());
  group.params = params_path;
  std::shared_ptr<const config::WorldSpec> world;
  try {
    world = std::make_shared<const config::WorldSpec>(
        config::LoadWorldFile(config::ResolvePath(suite_path, group.world), params_path));
  } catch (const ConfigError& e) {  // the world's own error (a URDF's too: a ModelError)
    world_field.Fail(ConfigProblem{"", "", e.expected(), e.what()});
  }
  files_read->push_back(world->path);
  files_read->push_back(world->params_path);
  files_read->push_back(world->robot.urdf_path);  // a shipped model's is named by no file
  if (world->robot.tool) files_read->push_back(world->robot.tool->mount.urdf_path);  // nor a tool's
  group.mechanisms = ReadMechanisms(g, world, group.world, suite_path, files_read);
  group.controllers = ReadControllers(g.Find("controllers"), *world);
  if (const std::optional<YamlValue> start = g.Find("start"))
    group.start = ReadStart(*start, *world, group);
  group.settings = ReadGrid(g.Find("grid"), *world);
  group.seeds = ReadSeeds(g.Value("seeds"));
  group.perturb = ReadPerturb(g.Find("perturb"));
  g.Finish();
  return group;
}

// Numbers the episodes (group, mechanism, controller, setting, seed; the seed varies fastest) and
// draws their perturbations. Returns the canonical text of the expansion, for the suite's hash.
std::string Expand(Suite* suite) {
  std::string canonical = "ajar suite " + suite->name + "\n";
  for (int g = 0; g < static_cast<int>(suite->groups.size()); ++g) {
    const SuiteGroup& group = suite->groups[static_cast<std::size_t>(g)];
    for (int m = 0; m < static_cast<int>(group.mechanisms.size()); ++m) {
      const SuiteMechanism& mech = group.mechanisms[static_cast<std::size_t>(m)];
      const MechanismValues nominal =
          Nominal(mech.world->mechanisms[static_cast<std::size_t>(mech.index)]);
      for (robot::ControllerKind controller : group.controllers) {
        for (int s = 0; s < static_cast<int>(group.settings.size()); ++s) {
          for (std::uint64_t seed : group.seeds) {
            SuiteEpisode e;
            e.id = static_cast<long>(suite->episodes.size());
            e.group = g;
            e.mechanism = m;
            e.setting = s;
            e.controller = controller;
            e.seed = seed;
            const std::string key = std::to_string(g) + '\0' + group.world + '\0' + mech.name +
                                    '\0' + std::to_string(seed);
            e.stream = StableHash(key);
            e.sensor_seed = StableHash(key + '\0' + "sensors");
            e.values = Perturb(nominal, group.perturb, e.stream);
            suite->episodes.push_back(e);
            char line[256];
            std::snprintf(line, sizeof line, "%ld %d %s %.17g %.17g %.17g %.17g %.17g ", e.id, g,
                          robot::ToString(controller), e.values.mass_kg, e.values.damping,
                          e.values.friction, e.values.spring_stiffness, e.values.spring_preload);
            canonical += line + group.name + ' ' + group.world + ' ' + mech.name + ' ' +
                         std::to_string(seed);
            for (const ParamOverride& o : group.settings[static_cast<std::size_t>(s)].overrides)
              canonical += ' ' + o.path + '=' + o.value;
            // Only a start from home is written: the hashes of suites without one stay as they were.
            if (group.start == sim::EpisodeStart::kHome) canonical += " start=home";
            canonical += '\n';
          }
        }
      }
    }
  }
  return canonical;
}

void AppendHex(std::uint64_t v, std::string* out) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(v));
  *out += text;
}

}  // namespace

std::uint64_t StableHash(const std::string& bytes) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}

MechanismValues Perturb(const MechanismValues& nominal, const PerturbRanges& r,
                        std::uint64_t stream) {
  scenario::PortableRandom random(stream);
  const auto factor = [&random](double range) {
    return 1.0 + range * (2.0 * random.Uniform01() - 1.0);
  };
  MechanismValues v;
  v.mass_kg = nominal.mass_kg * factor(r.mass);
  v.damping = nominal.damping * factor(r.damping);
  v.friction = nominal.friction * factor(r.friction);
  v.spring_stiffness = nominal.spring_stiffness * factor(r.spring);
  v.spring_preload = nominal.spring_preload * factor(r.preload);
  return v;
}

Suite LoadSuite(const std::string& path) {
  YamlMap top(config::LoadYamlFile(path), path, "");
  Suite suite;
  suite.path = path;
  suite.name = top.String("name");
  if (!IsPlainName(suite.name))
    top.Fail(ConfigProblem{"name", "", "letters, digits, '-', '_' and '.' only",
                           "expected letters, digits, '-', '_' and '.' only (it names the output "
                           "file), got '" + suite.name + "'"});
  std::vector<std::string> files_read;
  double episodes = 0;  // a double: the product of four counts may overflow a long
  for (const YamlValue& item : top.Value("groups").Items()) {
    suite.groups.push_back(ReadGroup(item.Map(), path, &files_read));
    const SuiteGroup& group = suite.groups.back();
    for (std::size_t g = 0; g + 1 < suite.groups.size(); ++g)
      if (suite.groups[g].name == group.name)
        item.Map().Fail(ConfigProblem{"name", "", "a group name not used before",
                                      "group name '" + group.name + "' is used twice"});
    episodes += static_cast<double>(group.mechanisms.size()) *
                static_cast<double>(group.controllers.size()) *
                static_cast<double>(group.settings.size()) *
                static_cast<double>(group.seeds.size());
    if (episodes > kMaxEpisodes)
      item.Fail(ConfigProblem{"", "", "at most 10^8 episodes",
                              "the suite has more than 10^8 episodes with this group"});
  }
  top.Finish();
  std::string canonical = Expand(&suite);
  canonical += "ajar " AJAR_VERSION " schema " + std::to_string(kEpisodeSchemaVersion) + "\n";
  suite.inputs = CollectInputFiles(files_read);
  for (const InputFile& file : suite.inputs) canonical += file.hash + '\n';
  AppendHex(StableHash(canonical), &suite.hash);
  return suite;
}

std::pair<config::WorldSpec, int> EpisodeWorld(const Suite& suite, const SuiteEpisode& e) {
  const SuiteGroup& group = suite.groups.at(static_cast<std::size_t>(e.group));
  const SuiteMechanism& mech = group.mechanisms.at(static_cast<std::size_t>(e.mechanism));
  config::WorldSpec world = *mech.world;
  world.params = group.settings.at(static_cast<std::size_t>(e.setting)).params;
  SetMechanismValues(e.values, &world.mechanisms.at(static_cast<std::size_t>(mech.index)));
  return {std::move(world), mech.index};
}

void SetMechanismValues(const MechanismValues& values, config::MechanismSpec* m) {
  // Scaling the mass scales the inertia tensor with it: the same body, denser or lighter.
  m->inertial.I_C_L *= values.mass_kg / m->inertial.mass_kg;
  m->inertial.mass_kg = values.mass_kg;
  m->damping = values.damping;
  m->friction = values.friction;
  m->spring_stiffness = values.spring_stiffness;
  m->spring_preload = values.spring_preload;
}

config::ParameterFile ParamsWithOverrides(const config::WorldSpec& world,
                                          const std::vector<ParamOverride>& overrides) {
  YAML::Node tree = YAML::Load(ReadFileBytes(world.params_path));
  std::string with;
  for (const ParamOverride& o : overrides) {
    std::vector<std::string> parts;
    std::string part;
    std::istringstream in(o.path);
    while (std::getline(in, part, '.')) parts.push_back(part);
    const bool dotted = !parts.empty() && o.path.back() != '.' &&
                        std::none_of(parts.begin(), parts.end(),
                                     [](const std::string& p) { return p.empty(); });
    if (!dotted)
      throw ConfigError(world.params_path, 0,
                        ConfigProblem{"", o.path,
                                      "a dotted parameter path like 'joint.kappa_d_N_per_s'",
                                      "expected a dotted parameter path like "
                                      "'joint.kappa_d_N_per_s', got '" + o.path + "'"});
    YAML::Node map = tree;
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
      if (!map[parts[i]]) map[parts[i]] = YAML::Node(YAML::NodeType::Map);
      YAML::Node child = map[parts[i]];
      if (!child.IsMap())
        throw ConfigError(world.params_path, 0,
                          ConfigProblem{"", o.path, "a value of the parameter file",
                                        "'" + parts[i] + "' of '" + o.path +
                                            "' is a value in the parameter file, not a section"});
      map.reset(child);  // not `map = child`: that would overwrite the node map refers to
    }
    map[parts.back()] = YAML::Load(o.value);
    with += (with.empty() ? "" : ", ") + o.path + " = " + o.value;
  }
  if (overrides.empty()) return config::LoadParamsFile(world.params_path, world.time_step_s);
  YAML::Emitter out;
  out << tree;
  return config::LoadParamsFromYaml(out.c_str(), world.params_path + " with " + with,
                                    world.time_step_s);
}

void UseController(Suite* suite, robot::ControllerFactory controller) {
  for (const SuiteGroup& group : suite->groups)
    if (group.controllers.size() != 1)
      throw ConfigError(suite->path + ": group '" + group.name + "' lists " +
                             std::to_string(group.controllers.size()) +
                             " controllers; a controller plugin replaces them and would run once "
                             "for each: give a suite whose groups list one controller");
  const std::string canonical = suite->hash + "\ncontroller: " + controller.name;
  suite->hash.clear();
  AppendHex(StableHash(canonical), &suite->hash);
  suite->custom_controller = std::move(controller);
}

std::string EpisodeControllerName(const Suite& suite, const SuiteEpisode& e) {
  return suite.custom_controller ? suite.custom_controller->name : robot::ToString(e.controller);
}

sim::EpisodeResult RunSuiteEpisode(const Suite& suite, const SuiteEpisode& e) {
  const auto [world, index] = EpisodeWorld(suite, e);
  sim::EpisodeOptions options;
  if (suite.custom_controller) options.custom_controller = suite.custom_controller;
  else options.controller = e.controller;
  options.seed = e.sensor_seed;
  options.start = suite.groups.at(static_cast<std::size_t>(e.group)).start;
  try {
    return sim::RunEpisode(world, index, options);
  } catch (const std::exception& error) {
    // One episode that cannot run (a perturbed mechanism a URDF or a check rejects, say) is a
    // result of its own: the sweep goes on with the next.
    return FailedEpisodeResult(suite, e, std::string("error: ") + error.what());
  }
}

sim::EpisodeResult FailedEpisodeResult(const Suite& suite, const SuiteEpisode& e,
                                       std::string reason) {
  const SuiteGroup& group = suite.groups.at(static_cast<std::size_t>(e.group));
  const SuiteMechanism& mech = group.mechanisms.at(static_cast<std::size_t>(e.mechanism));
  sim::EpisodeResult failed;
  failed.world = mech.world->path;
  failed.mechanism = mech.world->mechanisms.at(static_cast<std::size_t>(mech.index)).name;
  failed.controller = EpisodeControllerName(suite, e);
  failed.reason = std::move(reason);
  return failed;
}

}  // namespace ajar::bench
