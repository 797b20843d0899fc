#include "suite.h"

#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include "ajar/config/world_file.h"
#include "ajar/geometry/kinematic_chain.h"
#include "ajar/robot/builtin_controllers.h"
#include "ajar/scenario/random_mechanism.h"

namespace ajar::bench {
namespace {


constexpr int kMaxSeedCount = 1000000;
constexpr int kMaxRandomMechanisms = 100000;
constexpr double kMaxPerturb = 0.9;  // a factor stays >= 0.1: a mass never reaches zero
constexpr double kMaxEpisodes = 1e8;

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": cannot open file");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string Describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  return node.IsSequence() ? "a list" : "a mapping";
}

// A node of the suite file and the dotted field path it was reached by: every complaint names
// the suite file, the node's line and that path, as the world files' reader does.
class Field {
 public:
  Field(YAML::Node node, const std::string& file, std::string path)
      : node_(std::move(node)), file_(&file), path_(std::move(path)) {}

  [[noreturn]] void Fail(const std::string& what) const {
    throw ConfigError(*file_ + ":" + std::to_string(node_.Mark().line + 1) + ": field '" + path_ +
                      "': " + what);
  }
  const YAML::Node& node() const { return node_; }
  Field Child(const YAML::Node& node, const std::string& key) const {
    return Field(node, *file_, path_.empty() ? key : path_ + "." + key);
  }
  Field Item(std::size_t i) const {
    return Field(node_[i], *file_, path_ + "[" + std::to_string(i) + "]");
  }

  std::string String() const {
    if (!node_.IsScalar() || node_.Scalar().empty())
      Fail("expected a non-empty string, got " + Describe(node_));
    return node_.Scalar();
  }
  double Number(double min, double max) const {
    double value = 0;  // yaml-cpp's decoding takes the whole scalar or nothing
    if (!node_.IsScalar() || !YAML::convert<double>::decode(node_, value) || !std::isfinite(value))
      Fail("expected a finite number, got " + Describe(node_));
    if (value < min || value > max)
      Fail("value " + node_.Scalar() + " is out of range, expected in [" + Num(min) + ", " +
           Num(max) + "]");
    return value;
  }
  int Count(int min, int max) const {
    const double value = Number(min, max);
    if (value != std::floor(value)) Fail("expected a whole number, got " + Describe(node_));
    return static_cast<int>(value);
  }
  std::uint64_t Seed() const {
    const std::optional<std::uint64_t> seed =
        node_.IsScalar() ? scenario::ParseSeed(node_.Scalar()) : std::nullopt;
    if (!seed) Fail("expected a seed of decimal digits in [0, 18446744073709551615], got " + Describe(node_));
    return *seed;
  }
  /// The items of a non-empty list.
  std::vector<Field> Items() const {
    if (!node_.IsSequence() || node_.size() == 0)
      Fail("expected a non-empty list, got " + Describe(node_));
    std::vector<Field> items;
    for (std::size_t i = 0; i < node_.size(); ++i) items.push_back(Item(i));
    return items;
  }

 private:
  static std::string Num(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", v);
    return text;
  }

  YAML::Node node_;
  const std::string* file_;
  std::string path_;
};

// A mapping whose every field must be read: Finish() rejects the others (a misspelt field is an
// error, not a silent default).
class Mapping {
 public:
  explicit Mapping(Field field) : field_(std::move(field)) {
    if (!field_.node().IsMap()) field_.Fail("expected a mapping of fields, got " + Describe(field_.node()));
  }
  bool Has(const std::string& key) const { return field_.node()[key].IsDefined(); }
  Field Get(const std::string& key) {
    if (!Has(key)) field_.Child(field_.node(), key).Fail("missing (required)");
    read_.insert(key);
    return field_.Child(field_.node()[key], key);
  }
  std::optional<Field> Find(const std::string& key) {
    if (!Has(key)) return std::nullopt;
    return Get(key);
  }
  /// Every field, in the file's order (all count as read).
  std::vector<std::pair<std::string, Field>> Entries() {
    std::vector<std::pair<std::string, Field>> entries;
    for (auto it = field_.node().begin(); it != field_.node().end(); ++it) {
      const std::string key = it->first.Scalar();
      read_.insert(key);
      entries.emplace_back(key, field_.Child(it->second, key));
    }
    return entries;
  }
  void Finish() const {
    for (auto it = field_.node().begin(); it != field_.node().end(); ++it) {
      const std::string key = it->first.Scalar();
      if (read_.count(key) == 0) field_.Child(it->first, key).Fail("unknown field");
    }
  }
  const Field& field() const { return field_; }

 private:
  Field field_;
  std::set<std::string> read_;
};

std::string ResolvePath(const std::string& suite_path, const std::string& path) {
  const std::filesystem::path p(path);
  if (p.is_absolute()) return p.lexically_normal().string();
  return (std::filesystem::path(suite_path).parent_path() / p).lexically_normal().string();
}

// A name that can stand in a file name (the default output is bench-<suite name>.jsonl).
bool IsPlainName(const std::string& name) {
  for (char c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.') return false;
  return !name.empty() && name[0] != '.';
}

// The message of an error raised while reading `source`, without its "source:line: " prefix (the
// line is of text the suite made, no use to its reader).
std::string WithoutLocation(const std::string& message, const std::string& source) {
  if (message.rfind(source + ":", 0) != 0) return message;
  std::size_t i = source.size() + 1;
  while (i < message.size() && std::isdigit(static_cast<unsigned char>(message[i]))) ++i;
  return message.compare(i, 2, ": ") == 0 ? message.substr(i + 2) : message;
}

// Sets `path` (dotted) in the parameter tree to `value`, making the sections it names; the
// parameter reader then rejects whatever the file format does not know.
void SetParam(YAML::Node map, const std::vector<std::string>& parts, std::size_t i,
              const YAML::Node& value, const Field& field) {
  if (i + 1 == parts.size()) {
    map[parts[i]] = YAML::Clone(value);
    return;
  }
  if (!map[parts[i]]) map[parts[i]] = YAML::Node(YAML::NodeType::Map);
  YAML::Node child = map[parts[i]];
  if (!child.IsMap()) {
    std::string prefix;
    for (std::size_t k = 0; k <= i; ++k) prefix += (k ? "." : "") + parts[k];
    field.Fail("'" + prefix + "' is a value in the parameter file, not a section");
  }
  SetParam(child, parts, i + 1, value, field);
}

std::vector<std::string> SplitPath(const std::string& path, const Field& field) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(path);
  while (std::getline(in, part, '.')) {
    if (part.empty()) field.Fail("expected a dotted parameter path like 'joint.kappa_d_N_per_s'");
    parts.push_back(part);
  }
  if (parts.empty() || path.back() == '.')
    field.Fail("expected a dotted parameter path like 'joint.kappa_d_N_per_s'");
  return parts;
}

// One grid value: where it stands in the suite and what it sets.
struct GridValue {
  Field field;
  std::vector<std::string> parts;
  ParamOverride override_;
};

// Reads the parameter file with `values` applied, checked exactly as the file itself is
// (config::LoadParamsFromYaml) and against the world; a rejection names `blame`.
config::ParameterFile ParamsWith(const YAML::Node& params_file, const config::WorldSpec& world,
                                 const std::vector<const GridValue*>& values, const Field& blame) {
  YAML::Node tree = YAML::Clone(params_file);
  std::string with;
  for (const GridValue* v : values) {
    SetParam(tree, v->parts, 0, v->field.node(), v->field);
    with += (with.empty() ? "" : ", ") + v->override_.path + " = " + v->override_.value;
  }
  YAML::Emitter out;
  out << tree;
  const std::string source = world.params_path + " with " + with;
  try {
    config::WorldSpec checked = world;
    checked.params = config::LoadParamsFromYaml(out.c_str(), source);
    config::CheckParamsFitWorld(checked);
    return checked.params;
  } catch (const ConfigError& e) {
    blame.Fail("the parameter file " + world.params_path + " with " + with +
               " is rejected: " + WithoutLocation(e.what(), source));
  }
}

// The grid's cross product (the last path varies fastest), each point checked.
std::vector<ParamSetting> ReadGrid(std::optional<Field> grid, const config::WorldSpec& world) {
  if (!grid) return {ParamSetting{{}, world.params}};
  const YAML::Node params_file = YAML::Load(ReadText(world.params_path));
  std::vector<std::vector<GridValue>> axes;
  Mapping map(*grid);
  for (auto& [path, field] : map.Entries()) {
    const std::vector<std::string> parts = SplitPath(path, field);
    std::vector<Field> items = field.node().IsSequence() ? field.Items() : std::vector<Field>{field};
    std::vector<GridValue> axis;
    for (const Field& item : items) {
      if (!item.node().IsScalar()) item.Fail("expected a parameter value, got " + Describe(item.node()));
      for (const GridValue& earlier : axis)
        if (earlier.override_.value == item.node().Scalar()) item.Fail("value given twice");
      axis.push_back(GridValue{item, parts, ParamOverride{path, item.node().Scalar()}});
      // Each value alone first, so that a bad one is named where it stands.
      ParamsWith(params_file, world, {&axis.back()}, item);
    }
    axes.push_back(std::move(axis));
  }
  map.Finish();
  if (axes.empty()) grid->Fail("expected at least one parameter path");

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

std::vector<SuiteMechanism> ReadMechanisms(Mapping& g, const std::shared_ptr<const config::WorldSpec>& world,
                                           const std::string& world_path, const std::string& suite_path,
                                           std::vector<std::string>* files_read) {
  const bool named = g.Has("mechanisms"), random = g.Has("random_mechanisms");
  if (named == random)
    g.field().Fail("give exactly one of 'mechanisms' (names or 'all') and 'random_mechanisms'");
  if (named && g.Has("random_ranges")) g.Get("random_ranges").Fail("is for a group of 'random_mechanisms'");
  std::vector<SuiteMechanism> out;
  if (named) {
    const Field f = g.Get("mechanisms");
    if (f.node().IsScalar() && f.node().Scalar() == "all") {
      for (std::size_t i = 0; i < world->mechanisms.size(); ++i)
        out.push_back({world->mechanisms[i].name, world, static_cast<int>(i)});
      return out;
    }
    if (f.node().IsScalar()) f.Fail("expected 'all' or a list of mechanism names, got " + Describe(f.node()));
    for (const Field& item : f.Items()) {
      const std::string name = item.String();
      const std::optional<int> index = world->FindMechanism(name);
      if (!index) {
        std::string names;
        for (const auto& m : world->mechanisms) names += (names.empty() ? "" : ", ") + m.name;
        item.Fail("world " + world_path + " has no mechanism '" + name + "' (it has: " + names + ")");
      }
      for (const SuiteMechanism& earlier : out)
        if (earlier.name == name) item.Fail("mechanism '" + name + "' given twice");
      out.push_back({name, world, *index});
    }
    return out;
  }
  Mapping r(g.Get("random_mechanisms"));
  const Field first_field = r.Get("first_seed");
  const std::uint64_t first = first_field.Seed();
  const int count = r.Get("count").Count(1, kMaxRandomMechanisms);
  r.Finish();
  if (first > std::numeric_limits<std::uint64_t>::max() - static_cast<std::uint64_t>(count - 1))
    first_field.Fail("first_seed + count - 1 is beyond 2^64 - 1");
  // The group's own ranges file, or the shipped one; its text is in the suite's hash.
  const std::optional<Field> ranges_field = g.Find("random_ranges");
  const std::string ranges_path = ranges_field ? ResolvePath(suite_path, ranges_field->String()) : "";
  scenario::RandomMechanismRanges ranges;
  try {
    ranges = ranges_field ? scenario::LoadRandomMechanismRanges(ranges_path)
                          : scenario::ShippedRandomMechanismRanges();
    files_read->push_back(ranges_field ? ranges_path : scenario::ShippedRandomMechanismRangesPath());
  } catch (const ConfigError& e) {
    (ranges_field ? *ranges_field : r.field()).Fail(e.what());
  }
  for (int k = 0; k < count; ++k) {
    const std::uint64_t seed = first + static_cast<std::uint64_t>(k);
    try {
      const scenario::RandomMechanism drawn = scenario::DrawRandomMechanism(seed, ranges, *world);
      out.push_back({drawn.spec.name,
                     std::make_shared<const config::WorldSpec>(scenario::RandomMechanismWorld(*world, drawn)), 0});
    } catch (const std::exception& e) {  // ConfigError: nothing drawn passes; ModelError
      r.field().Fail("random mechanism of seed " + std::to_string(seed) + ": " + e.what());
    }
  }
  return out;
}

std::vector<robot::ControllerKind> ReadControllers(std::optional<Field> f, const config::WorldSpec& world) {
  if (!f) return {robot::DefaultController(world.robot)};
  std::vector<robot::ControllerKind> out;
  for (const Field& item : f->Items()) {
    const std::string name = item.String();
    const std::optional<robot::ControllerKind> kind = robot::ControllerKindFromString(name);
    if (!kind) item.Fail("expected joint, follow or cartesian, got '" + name + "'");
    const std::string mismatch = sim::ControllerMismatch(world, *kind);
    if (!mismatch.empty()) item.Fail(mismatch);
    for (robot::ControllerKind earlier : out)
      if (earlier == *kind) item.Fail("controller '" + name + "' given twice");
    out.push_back(*kind);
  }
  return out;
}

std::vector<std::uint64_t> ReadSeeds(const Field& f) {
  std::vector<std::uint64_t> seeds;
  if (f.node().IsScalar()) {
    const int count = f.Count(1, kMaxSeedCount);
    for (int k = 0; k < count; ++k) seeds.push_back(static_cast<std::uint64_t>(k));
    return seeds;
  }
  for (const Field& item : f.Items()) {
    const std::uint64_t seed = item.Seed();
    for (std::uint64_t earlier : seeds)
      if (earlier == seed) item.Fail("seed " + item.node().Scalar() + " given twice");
    seeds.push_back(seed);
  }
  return seeds;
}

PerturbRanges ReadPerturb(std::optional<Field> f) {
  PerturbRanges p;
  if (!f) return p;
  Mapping m(*f);
  const auto read = [&m](const char* key, double* value) {
    if (const std::optional<Field> field = m.Find(key)) *value = field->Number(0, kMaxPerturb);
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

SuiteGroup ReadGroup(Mapping g, const std::string& suite_path, std::vector<std::string>* files_read) {
  SuiteGroup group;
  group.name = g.Get("name").String();
  const Field world_field = g.Get("world");
  group.world = world_field.String();
  std::string params_path;
  if (const std::optional<Field> p = g.Find("params")) params_path = ResolvePath(suite_path, p->String());
  std::shared_ptr<const config::WorldSpec> world;
  try {
    world = std::make_shared<const config::WorldSpec>(
        config::LoadWorldFile(ResolvePath(suite_path, group.world), params_path));
  } catch (const ConfigError& e) {
    world_field.Fail(e.what());
  } catch (const geometry::ModelError& e) {
    world_field.Fail(e.what());
  }
  files_read->push_back(world->path);
  files_read->push_back(world->params_path);
  group.mechanisms = ReadMechanisms(g, world, group.world, suite_path, files_read);
  group.controllers = ReadControllers(g.Find("controllers"), *world);
  if (const std::optional<Field> start = g.Find("start")) {
    const std::string name = start->String();
    const std::optional<sim::EpisodeStart> kind = sim::EpisodeStartFromString(name);
    if (!kind) start->Fail("expected 'grasped' or 'home', got '" + name + "'");
    if (*kind == sim::EpisodeStart::kHome && !world->robot.home_rad)
      start->Fail("'home' needs the world's robot.home_deg (" + world->path + " has none)");
    if (*kind == sim::EpisodeStart::kHome && world->robot.mobile_base && !world->params.mobile)
      start->Fail("'home' of a mobile robot needs the parameter file's 'mobile' section (its "
                  "critical zone; " + world->params_path + " has none)");
    if (*kind == sim::EpisodeStart::kHome && !world->params.approach)
      start->Fail("'home' needs the parameter file's 'approach' section (" + world->params_path +
                  " has none)");
    if (*kind == sim::EpisodeStart::kHome && group.mechanisms.front().world.get() != world.get())
      start->Fail("'home' is for a world's own mechanisms, not random ones (they stand alone)");
    group.start = *kind;
  }
  group.settings = ReadGrid(g.Find("grid"), *world);
  group.seeds = ReadSeeds(g.Get("seeds"));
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
      const MechanismValues nominal = Nominal(mech.world->mechanisms[static_cast<std::size_t>(mech.index)]);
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

MechanismValues Perturb(const MechanismValues& nominal, const PerturbRanges& r, std::uint64_t stream) {
  scenario::PortableRandom random(stream);
  const auto factor = [&random](double range) { return 1.0 + range * (2.0 * random.Uniform01() - 1.0); };
  MechanismValues v;
  v.mass_kg = nominal.mass_kg * factor(r.mass);
  v.damping = nominal.damping * factor(r.damping);
  v.friction = nominal.friction * factor(r.friction);
  v.spring_stiffness = nominal.spring_stiffness * factor(r.spring);
  v.spring_preload = nominal.spring_preload * factor(r.preload);
  return v;
}

Suite LoadSuite(const std::string& path) {
  const std::string text = ReadText(path);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(path + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  Suite suite;
  suite.path = path;
  Mapping top(Field(root, path, ""));
  const Field name = top.Get("name");
  suite.name = name.String();
  if (!IsPlainName(suite.name))
    name.Fail("expected letters, digits, '-', '_' and '.' only (it names the output file), got '" +
              suite.name + "'");
  std::vector<std::string> files_read;
  double episodes = 0;  // a double: the product of four counts may overflow a long
  for (const Field& item : top.Get("groups").Items()) {
    suite.groups.push_back(ReadGroup(Mapping(item), path, &files_read));
    const SuiteGroup& group = suite.groups.back();
    for (std::size_t g = 0; g + 1 < suite.groups.size(); ++g)
      if (suite.groups[g].name == group.name)
        Mapping(item).Get("name").Fail("group name '" + group.name + "' is used twice");
    episodes += static_cast<double>(group.mechanisms.size()) * static_cast<double>(group.controllers.size()) *
                static_cast<double>(group.settings.size()) * static_cast<double>(group.seeds.size());
    if (episodes > kMaxEpisodes) item.Fail("the suite has more than 10^8 episodes with this group");
  }
  top.Finish();
  std::string canonical = Expand(&suite);
  for (const std::string& file : files_read) canonical += ReadText(file);
  AppendHex(StableHash(canonical), &suite.hash);
  return suite;
}

std::pair<config::WorldSpec, int> EpisodeWorld(const Suite& suite, const SuiteEpisode& e) {
  const SuiteGroup& group = suite.groups.at(static_cast<std::size_t>(e.group));
  const SuiteMechanism& mech = group.mechanisms.at(static_cast<std::size_t>(e.mechanism));
  config::WorldSpec world = *mech.world;
  world.params = group.settings.at(static_cast<std::size_t>(e.setting)).params;
  config::MechanismSpec& m = world.mechanisms.at(static_cast<std::size_t>(mech.index));
  // Scaling the mass scales the inertia tensor with it: the same body, denser or lighter.
  m.inertial.I_C_L *= e.values.mass_kg / m.inertial.mass_kg;
  m.inertial.mass_kg = e.values.mass_kg;
  m.damping = e.values.damping;
  m.friction = e.values.friction;
  m.spring_stiffness = e.values.spring_stiffness;
  m.spring_preload = e.values.spring_preload;
  return {std::move(world), mech.index};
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
    sim::EpisodeResult failed;
    failed.world = world.path;
    failed.mechanism = world.mechanisms.at(static_cast<std::size_t>(index)).name;
    failed.controller = EpisodeControllerName(suite, e);
    failed.reason = std::string("error: ") + error.what();
    return failed;
  }
}

}  // namespace ajar::bench
