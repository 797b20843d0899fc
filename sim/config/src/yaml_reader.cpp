#include "ajar/config/yaml_reader.h"

#include <cmath>
#include <fstream>
#include <sstream>

namespace ajar::config {
namespace {

std::string Describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsSequence()) return "a list";
  return "a mapping";
}

std::string Join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

}  // namespace

YamlMap::YamlMap(YAML::Node node, std::string file, std::string field_path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(field_path)) {
  if (!node_.IsMap()) {
    std::ostringstream msg;
    msg << file_ << ":" << node_.Mark().line + 1 << ": field '" << (path_.empty() ? "<top>" : path_)
        << "': expected a mapping of fields, got " << Describe(node_);
    throw ConfigError(msg.str());
  }
}

void YamlMap::FailAt(const YAML::Node& node, const std::string& key,
                     const std::string& what) const {
  std::ostringstream msg;
  const int line = (node.IsDefined() ? node.Mark().line : node_.Mark().line) + 1;
  msg << file_ << ":" << line << ": field '" << Join(path_, key) << "': " << what;
  throw ConfigError(msg.str());
}

void YamlMap::Fail(const std::string& key, const std::string& what) const {
  YAML::Node child = node_[key];
  FailAt(child.IsDefined() ? child : node_, key, what);
}

bool YamlMap::Has(const std::string& key) const { return node_[key].IsDefined(); }

YAML::Node YamlMap::Get(const std::string& key) {
  YAML::Node child = node_[key];
  if (!child.IsDefined()) FailAt(node_, key, "missing (required)");
  read_.insert(key);
  return child;
}

double YamlMap::ToNumber(const YAML::Node& node, const std::string& key, double min,
                         double max) const {
  if (!node.IsScalar()) FailAt(node, key, "expected a number, got " + Describe(node));
  const std::string& text = node.Scalar();
  for (const char* special : {".nan", ".NaN", ".NAN", ".inf", ".Inf", ".INF", "+.inf", "-.inf",
                              "-.Inf", "+.Inf", "nan", "inf", "-inf"}) {
    if (text == special) FailAt(node, key, "expected a finite number, got '" + text + "'");
  }
  double value = 0;
  std::size_t used = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size()) FailAt(node, key, "expected a number, got '" + text + "'");
  if (!std::isfinite(value)) FailAt(node, key, "expected a finite number, got '" + text + "'");
  if (value < min || value > max) {
    std::ostringstream what;
    what << "value " << text << " is out of range, expected ";
    if (std::isinf(max)) what << ">= " << min;
    else if (std::isinf(min)) what << "<= " << max;
    else what << "in [" << min << ", " << max << "]";
    FailAt(node, key, what.str());
  }
  return value;
}

double YamlMap::Number(const std::string& key, double min, double max) {
  return ToNumber(Get(key), key, min, max);
}

int YamlMap::Integer(const std::string& key, int min, int max) {
  YAML::Node node = Get(key);
  const double value = ToNumber(node, key, min, max);
  if (value != std::floor(value)) FailAt(node, key, "expected a whole number, got " + Describe(node));
  return static_cast<int>(value);
}

std::string YamlMap::String(const std::string& key) {
  YAML::Node node = Get(key);
  if (!node.IsScalar() || node.Scalar().empty())
    FailAt(node, key, "expected a non-empty string, got " + Describe(node));
  return node.Scalar();
}

bool YamlMap::Boolean(const std::string& key) {
  YAML::Node node = Get(key);
  if (node.IsScalar() && (node.Scalar() == "true" || node.Scalar() == "false"))
    return node.Scalar() == "true";
  FailAt(node, key, "expected true or false, got " + Describe(node));
}

std::vector<double> YamlMap::Numbers(const std::string& key) {
  YAML::Node node = Get(key);
  if (!node.IsSequence()) FailAt(node, key, "expected a list of numbers, got " + Describe(node));
  std::vector<double> values;
  for (std::size_t i = 0; i < node.size(); ++i)
    values.push_back(ToNumber(node[i], key + "[" + std::to_string(i) + "]", -kInf, kInf));
  return values;
}

Eigen::Vector3d YamlMap::Vector3(const std::string& key, double min, double max) {
  YAML::Node node = Get(key);
  if (!node.IsSequence() || node.size() != 3)
    FailAt(node, key, "expected a list of 3 numbers, got " + Describe(node) +
                          (node.IsSequence() ? " of " + std::to_string(node.size()) : ""));
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) v[i] = ToNumber(node[i], key + "[" + std::to_string(i) + "]", min, max);
  return v;
}

Eigen::Vector3d YamlMap::UnitVector3(const std::string& key) {
  const Eigen::Vector3d v = Vector3(key);
  if (v.norm() < 1e-9) Fail(key, "expected a non-zero direction, got [0, 0, 0]");
  return v.normalized();
}

double YamlMap::Angle(const std::string& key, double min_rad, double max_rad) {
  const bool deg = Has(key + "_deg"), rad = Has(key + "_rad");
  if (Has(key)) Fail(key, "an angle needs its unit: write '" + key + "_deg' or '" + key + "_rad'");
  if (deg && rad) Fail(key + "_deg", "give '" + key + "_deg' or '" + key + "_rad', not both");
  if (!deg && !rad) FailAt(node_, key + "_deg", "missing (required; or '" + key + "_rad')");
  constexpr double kDegToRad = M_PI / 180.0;
  if (deg) return Number(key + "_deg", min_rad / kDegToRad, max_rad / kDegToRad) * kDegToRad;
  return Number(key + "_rad", min_rad, max_rad);
}

std::vector<double> YamlMap::Angles(const std::string& key) {
  const bool deg = Has(key + "_deg"), rad = Has(key + "_rad");
  if (Has(key)) Fail(key, "angles need their unit: write '" + key + "_deg' or '" + key + "_rad'");
  if (deg && rad) Fail(key + "_deg", "give '" + key + "_deg' or '" + key + "_rad', not both");
  if (!deg && !rad) FailAt(node_, key + "_deg", "missing (required; or '" + key + "_rad')");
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

YamlMap YamlMap::Map(const std::string& key) {
  YAML::Node node = Get(key);
  if (!node.IsMap()) FailAt(node, key, "expected a mapping of fields, got " + Describe(node));
  return YamlMap(node, file_, Join(path_, key));
}

std::vector<YamlMap> YamlMap::List(const std::string& key) {
  YAML::Node node = Get(key);
  if (!node.IsSequence()) FailAt(node, key, "expected a list, got " + Describe(node));
  std::vector<YamlMap> items;
  for (std::size_t i = 0; i < node.size(); ++i) {
    if (!node[i].IsMap())
      FailAt(node[i], key + "[" + std::to_string(i) + "]",
             "expected a mapping of fields, got " + Describe(node[i]));
    items.emplace_back(node[i], file_, Join(path_, key) + "[" + std::to_string(i) + "]");
  }
  return items;
}

void YamlMap::Finish() const {
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (read_.count(key) == 0) FailAt(it->first, key, "unknown field");
  }
}

YAML::Node LoadYamlFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open file");
  try {
    return YAML::Load(in);
  } catch (const YAML::Exception& e) {
    std::ostringstream msg;
    msg << path << ":" << e.mark.line + 1 << ": not valid YAML: " << e.msg;
    throw ConfigError(msg.str());
  }
}

}  // namespace ajar::config
