#include "ajar/config/yaml_reader.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace ajar::config {
namespace {

// What came, for a message: "'text'" for a scalar, else its kind.
std::string Describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsSequence()) return "a list";
  return "a mapping";
}

// What came, for ConfigError::value(): a scalar's text as written, else its kind ("" for nothing).
std::string ValueText(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "";
  if (node.IsScalar()) return node.Scalar();
  return node.IsSequence() ? "a list" : "a mapping";
}

std::string Join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

int LineOf(const YAML::Node& node) { return node.Mark().line + 1; }

// `problem` at `node`'s line of `file`: the one place the reader's errors are made.
[[noreturn]] void Throw(const std::string& file, const YAML::Node& node, ConfigProblem problem) {
  throw ConfigError(file, LineOf(node), std::move(problem));
}

// "in [min, max]", ">= min" or "<= max".
std::string Range(double min, double max) {
  std::ostringstream text;
  if (std::isinf(max)) text << ">= " << min;
  else if (std::isinf(min)) text << "<= " << max;
  else text << "in [" << min << ", " << max << "]";
  return text.str();
}

// The field `key` (maybe "name[i]") of mapping `map`, or an item of that list; as the file may
// give a struct's field in rad: in deg. Sets *file_key to the key the file uses and *line to the
// line of that key (of a block mapping or list, the line it is named on) or item.
YAML::Node FindField(const YAML::Node& map, const std::string& key, std::string* file_key,
                     int* line) {
  std::string name = key, index;
  if (const std::size_t bracket = key.find('['); bracket != std::string::npos) {
    name = key.substr(0, bracket);
    index = key.substr(bracket);
  }
  if (!map.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  std::vector<std::string> names = {name};
  if (const std::size_t rad = name.find("_rad"); rad != std::string::npos)
    names.push_back(name.substr(0, rad) + "_deg" + name.substr(rad + 4));
  for (const std::string& candidate : names) {
    for (auto it = map.begin(); it != map.end(); ++it) {
      if (!it->first.IsScalar() || it->first.Scalar() != candidate) continue;
      *file_key = candidate + index;
      *line = LineOf(it->first);
      if (index.empty()) return it->second;
      const std::size_t i = std::stoul(index.substr(1));
      if (!it->second.IsSequence() || i >= it->second.size())
        return YAML::Node(YAML::NodeType::Undefined);
      *line = LineOf(it->second[i]);
      return it->second[i];
    }
  }
  return YAML::Node(YAML::NodeType::Undefined);
}

// Fails with `problem`, its field a dotted path below `node` (at `path` in `file`), placed at the
// deepest part of the path the file has.
[[noreturn]] void FailBelow(const YAML::Node& node, const std::string& file,
                            const std::string& path, ConfigProblem problem) {
  // The nodes walked down, each held by value: assigning a YAML::Node would rebind the node it
  // held, changing the document.
  std::vector<YAML::Node> walked = {node};
  int line = LineOf(node);
  std::string at_path = path;
  std::istringstream parts(problem.field);
  std::string part;
  bool found = true;
  while (found && std::getline(parts, part, '.')) {
    std::string file_key;
    int key_line = 0;
    YAML::Node child = FindField(walked.back(), part, &file_key, &key_line);
    found = child.IsDefined();
    if (found) {
      walked.push_back(std::move(child));
      line = key_line;
      at_path = Join(at_path, file_key);
    }
  }
  if (found) {
    const YAML::Node& at = walked.back();
    problem.field = at_path;
    if (at.IsScalar() || problem.value.empty()) problem.value = ValueText(at);
  } else {
    problem.field = Join(path, problem.field);
  }
  throw ConfigError(file, line, std::move(problem));
}

const char* const kNotFinite[] = {".nan", ".NaN", ".NAN", ".inf", ".Inf", ".INF", "+.inf",
                                  "-.inf", "-.Inf", "+.Inf", "nan", "inf", "-inf"};

}  // namespace

// --- YamlValue ------------------------------------------------------------------------------

YamlValue::YamlValue(YAML::Node node, std::string file, std::string field_path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(field_path)) {}

int YamlValue::line() const { return LineOf(node_); }

void YamlValue::Fail(const std::string& what) const { Fail(ConfigProblem{"", "", "", what}); }

void YamlValue::Fail(ConfigProblem problem) const {
  if (!problem.field.empty()) FailBelow(node_, file_, path_, std::move(problem));
  problem.field = path_;
  if (problem.value.empty()) problem.value = ValueText(node_);
  Throw(file_, node_, std::move(problem));
}

double YamlValue::Number(double min, double max) const {
  if (!node_.IsScalar())
    Fail(ConfigProblem{"", "", "a number", "expected a number, got " + Describe(node_)});
  const std::string& text = node_.Scalar();
  for (const char* special : kNotFinite) {
    if (text == special)
      Fail(
          ConfigProblem{"", "", "a finite number", "expected a finite number, got '" + text + "'"});
  }
  double value = 0;
  std::size_t used = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size())
    Fail(ConfigProblem{"", "", "a number", "expected a number, got '" + text + "'"});
  if (!std::isfinite(value))
    Fail(ConfigProblem{"", "", "a finite number", "expected a finite number, got '" + text + "'"});
  if (value < min || value > max) {
    const std::string range = Range(min, max);
    Fail(ConfigProblem{"", "", range, "value " + text + " is out of range, expected " + range});
  }
  return value;
}

int YamlValue::Integer(int min, int max) const {
  const double value = Number(min, max);
  if (value != std::floor(value))
    Fail(
        ConfigProblem{"", "", "a whole number", "expected a whole number, got " + Describe(node_)});
  return static_cast<int>(value);
}

std::string YamlValue::String() const {
  if (!node_.IsScalar() || node_.Scalar().empty())
    Fail(ConfigProblem{"", "", "a non-empty string",
                       "expected a non-empty string, got " + Describe(node_)});
  return node_.Scalar();
}

bool YamlValue::Boolean() const {
  if (node_.IsScalar() && (node_.Scalar() == "true" || node_.Scalar() == "false"))
    return node_.Scalar() == "true";
  Fail(ConfigProblem{"", "", "true or false", "expected true or false, got " + Describe(node_)});
}

std::uint64_t YamlValue::Seed() const {
  const std::optional<std::uint64_t> seed =
      node_.IsScalar() ? ParseSeed(node_.Scalar()) : std::nullopt;
  if (!seed) {
    const std::string expected = "a seed of decimal digits in [0, 18446744073709551615]";
    Fail(ConfigProblem{"", "", expected, "expected " + expected + ", got " + Describe(node_)});
  }
  return *seed;
}

std::string YamlValue::Scalar(const std::string& expected) const {
  if (!node_.IsScalar())
    Fail(ConfigProblem{"", "", expected, "expected " + expected + ", got " + Describe(node_)});
  return node_.Scalar();
}

std::vector<YamlValue> YamlValue::Items() const {
  if (!node_.IsSequence() || node_.size() == 0)
    Fail(ConfigProblem{"", "", "a non-empty list",
                       "expected a non-empty list, got " + Describe(node_)});
  std::vector<YamlValue> items;
  for (std::size_t i = 0; i < node_.size(); ++i)
    items.emplace_back(node_[i], file_, path_ + "[" + std::to_string(i) + "]");
  return items;
}

YamlMap YamlValue::Map() const { return YamlMap(node_, file_, path_); }

// --- YamlMap --------------------------------------------------------------------------------

YamlMap::YamlMap(YAML::Node node, std::string file, std::string field_path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(field_path)) {
  if (!node_.IsMap()) {
    Throw(file_, node_,
          ConfigProblem{path_.empty() ? "<top>" : path_, ValueText(node_), "a mapping of fields",
                        "expected a mapping of fields, got " + Describe(node_)});
  }
}

int YamlMap::line() const { return LineOf(node_); }

void YamlMap::Fail(const std::string& key, const std::string& what) const {
  Fail(ConfigProblem{key, "", "", what});
}

void YamlMap::Fail(const ConfigProblem& problem) const {
  FailBelow(node_, file_, path_, problem);
}

void YamlMap::Check(const ConfigCheck& check) const {
  if (check) Fail(*check);
}

void YamlMap::FailHere(const std::string& what) const {
  Throw(file_, node_, ConfigProblem{path_, "", "", what});
}

bool YamlMap::Has(const std::string& key) const { return node_[key].IsDefined(); }

YAML::Node YamlMap::Get(const std::string& key) {
  YAML::Node child = node_[key];
  if (!child.IsDefined())
    Throw(file_, node_,
          ConfigProblem{Join(path_, key), "", "a value (required)", "missing (required)"});
  read_.insert(key);
  return child;
}

YamlValue YamlMap::Value(const std::string& key) {
  return YamlValue(Get(key), file_, Join(path_, key));
}

std::optional<YamlValue> YamlMap::Find(const std::string& key) {
  if (!Has(key)) return std::nullopt;
  return Value(key);
}

std::vector<YamlValue> YamlMap::ScalarOrList(const std::string& key) {
  YamlValue value = Value(key);
  if (value.IsList()) return value.Items();
  return {value};
}

std::vector<std::pair<std::string, YamlValue>> YamlMap::Entries() {
  std::vector<std::pair<std::string, YamlValue>> entries;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string key = it->first.Scalar();
    read_.insert(key);
    entries.emplace_back(key, YamlValue(it->second, file_, Join(path_, key)));
  }
  return entries;
}

double YamlMap::Number(const std::string& key, double min, double max) {
  return Value(key).Number(min, max);
}

int YamlMap::Integer(const std::string& key, int min, int max) {
  return Value(key).Integer(min, max);
}

std::string YamlMap::String(const std::string& key) { return Value(key).String(); }

bool YamlMap::Boolean(const std::string& key) { return Value(key).Boolean(); }

std::uint64_t YamlMap::Seed(const std::string& key) { return Value(key).Seed(); }

std::vector<double> YamlMap::Numbers(const std::string& key) {
  const YamlValue list = Value(key);
  if (!list.IsList())
    list.Fail(ConfigProblem{"", "", "a list of numbers",
                            "expected a list of numbers, got " + Describe(list.node())});
  std::vector<double> values;
  for (std::size_t i = 0; i < list.node().size(); ++i)
    values.push_back(
        YamlValue(list.node()[i], file_, list.field() + "[" + std::to_string(i) + "]").Number());
  return values;
}

Eigen::Vector3d YamlMap::Vector3(const std::string& key, double min, double max) {
  const YamlValue list = Value(key);
  const YAML::Node& node = list.node();
  if (!node.IsSequence() || node.size() != 3)
    list.Fail(ConfigProblem{"", "", "a list of 3 numbers",
                            "expected a list of 3 numbers, got " + Describe(node) +
                                (node.IsSequence() ? " of " + std::to_string(node.size()) : "")});
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i)
    v[i] = YamlValue(node[i], file_, list.field() + "[" + std::to_string(i) + "]").Number(min, max);
  return v;
}

Eigen::Vector3d YamlMap::UnitVector3(const std::string& key) {
  const Eigen::Vector3d v = Vector3(key);
  if (v.norm() < 1e-9)
    Fail(ConfigProblem{key, "[0, 0, 0]", "a non-zero direction",
                       "expected a non-zero direction, got [0, 0, 0]"});
  return v.normalized();
}

namespace {

// `key` of an angle field is given as exactly one of `key`_deg and `key`_rad; returns whether deg.
// `needs_unit`: "an angle needs its unit", "angles need their unit".
bool AngleInDegrees(const YamlMap& map, const std::string& key, const char* needs_unit) {
  const bool deg = map.Has(key + "_deg"), rad = map.Has(key + "_rad");
  const std::string units = "'" + key + "_deg' or '" + key + "_rad'";
  if (map.Has(key))
    map.Fail(ConfigProblem{key, "", units, std::string(needs_unit) + ": write " + units});
  if (deg && rad)
    map.Fail(ConfigProblem{key + "_deg", "", "one of " + units, "give " + units + ", not both"});
  if (!deg && !rad)
    map.Fail(ConfigProblem{key + "_deg", "", "a value (required)",
                           "missing (required; or '" + key + "_rad')"});
  return deg;
}

}  // namespace

double YamlMap::Angle(const std::string& key, double min_rad, double max_rad) {
  constexpr double kDegToRad = M_PI / 180.0;
  if (AngleInDegrees(*this, key, "an angle needs its unit"))
    return Number(key + "_deg", min_rad / kDegToRad, max_rad / kDegToRad) * kDegToRad;
  return Number(key + "_rad", min_rad, max_rad);
}

std::vector<double> YamlMap::Angles(const std::string& key) {
  const bool deg = AngleInDegrees(*this, key, "angles need their unit");
  std::vector<double> values = Numbers(deg ? key + "_deg" : key + "_rad");
  if (deg)
    for (double& v : values) v *= M_PI / 180.0;
  return values;
}

Eigen::Isometry3d YamlMap::Pose(const std::string& key) {
  YamlMap pose = Map(key);
  const Eigen::Vector3d xyz = pose.Vector3("xyz_m");
  const Eigen::Vector3d rpy = pose.Vector3("rpy_deg", -360, 360) * (M_PI / 180.0);
  pose.Finish();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = xyz;
  X.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return X;
}

YamlMap YamlMap::Map(const std::string& key) { return Value(key).Map(); }

std::vector<YamlMap> YamlMap::List(const std::string& key) {
  const YamlValue list = Value(key);
  if (!list.IsList())
    list.Fail(ConfigProblem{"", "", "a list", "expected a list, got " + Describe(list.node())});
  std::vector<YamlMap> items;
  for (std::size_t i = 0; i < list.node().size(); ++i)
    items.push_back(
        YamlValue(list.node()[i], file_, list.field() + "[" + std::to_string(i) + "]").Map());
  return items;
}

void YamlMap::Finish() const {
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (read_.count(key) == 0)
      Throw(file_, it->first,
            ConfigProblem{Join(path_, key), key, "a field this section knows", "unknown field"});
  }
}

std::string ResolvePath(const std::string& relative_to_file, const std::string& path) {
  const std::filesystem::path p(path);
  if (p.is_absolute()) return p.lexically_normal().string();
  return (std::filesystem::path(relative_to_file).parent_path() / p).lexically_normal().string();
}

YAML::Node ParseYaml(const std::string& text, const std::string& source_name) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(source_name, e.mark.line + 1,
                      ConfigProblem{"", "", "valid YAML", "not valid YAML: " + e.msg});
  }
}

YAML::Node LoadYamlFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path, 0, ConfigProblem{"", "", "a readable file", "cannot open file"});
  std::ostringstream text;
  text << in.rdbuf();
  return ParseYaml(text.str(), path);
}

std::optional<std::uint64_t> ParseSeed(const std::string& text) {
  if (text.empty() || text.size() > 20) return std::nullopt;
  std::uint64_t value = 0;
  for (char c : text) {
    if (c < '0' || c > '9') return std::nullopt;
    const std::uint64_t digit = static_cast<std::uint64_t>(c - '0');
    if (value > (std::numeric_limits<std::uint64_t>::max() - digit) / 10) return std::nullopt;
    value = value * 10 + digit;
  }
  return value;
}

}  // namespace ajar::config
