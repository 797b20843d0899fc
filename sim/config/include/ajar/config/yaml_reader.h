#pragma once
// The one checked reader of ajar's YAML files (world, parameter, faults and suite files): every
// read names the file, the line and the field on failure (a ConfigError with those, the value that
// came and what was expected), and YamlMap::Finish() rejects fields that were never read (a
// misspelt field is an error, not a silent default).
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "ajar/config/seed.h"
#include "ajar/config/world_file.h"  // ConfigError, for the readers that include only this
#include "ajar/controller/config_error.h"

namespace ajar::config {

class YamlMap;

/// One value of a file (a scalar, a list or a mapping) and the field path it was reached by
/// ("groups[0].seeds"). Its reads fail at its line.
class YamlValue {
 public:
  YamlValue(YAML::Node node, std::string file, std::string field_path);

  /// A finite number in [min, max].
  double Number(double min = -kInf, double max = kInf) const;
  /// A whole number in [min, max].
  int Integer(int min, int max) const;
  std::string String() const;  ///< a non-empty string
  bool Boolean() const;        ///< `true` or `false`
  /// A seed: decimal digits, 0 to 2^64 - 1 (ParseSeed).
  std::uint64_t Seed() const;
  /// A scalar's text as written, whatever it says; anything else fails, "expected <expected>".
  std::string Scalar(const std::string& expected) const;
  bool IsScalar() const { return node_.IsScalar(); }
  bool IsList() const { return node_.IsSequence(); }
  /// The items of a non-empty list.
  std::vector<YamlValue> Items() const;
  /// The value as a mapping of fields.
  YamlMap Map() const;

  /// Fails at this value: "<file>:<line>: field '<path>': <what>".
  [[noreturn]] void Fail(const std::string& what) const;
  /// Fails with `problem` at this value; its field, if any, is a path below it. Its value, if
  /// empty, is this value's text.
  [[noreturn]] void Fail(ConfigProblem problem) const;

  const YAML::Node& node() const { return node_; }
  const std::string& file() const { return file_; }
  const std::string& field() const { return path_; }
  int line() const;  ///< 1-based

  static constexpr double kInf = std::numeric_limits<double>::infinity();

 private:
  YAML::Node node_;
  std::string file_;
  std::string path_;
};

/// A checked view of a YAML mapping of fields. A field read is marked; Finish() rejects the rest.
class YamlMap {
 public:
  YamlMap(YAML::Node node, std::string file, std::string field_path);

  /// Reads and checks a scalar or vector field. min/max bound every number (inclusive).
  double Number(const std::string& key, double min = -kInf, double max = kInf);
  int Integer(const std::string& key, int min, int max);
  std::string String(const std::string& key);
  /// `true` or `false`.
  bool Boolean(const std::string& key);
  /// A seed (YamlValue::Seed).
  std::uint64_t Seed(const std::string& key);
  Eigen::Vector3d Vector3(const std::string& key, double min = -kInf, double max = kInf);
  Eigen::Vector3d UnitVector3(const std::string& key);
  std::vector<double> Numbers(const std::string& key);
  /// An angle given as `<key>_deg` or `<key>_rad` (exactly one), returned in rad.
  double Angle(const std::string& key, double min_rad = -kInf, double max_rad = kInf);
  /// The same for a list of angles.
  std::vector<double> Angles(const std::string& key);
  /// A pose: {xyz_m: [x, y, z], rpy_deg: [r, p, y]} (roll-pitch-yaw about fixed x, y, z).
  Eigen::Isometry3d Pose(const std::string& key);
  YamlMap Map(const std::string& key);
  /// A list of mappings (possibly empty).
  std::vector<YamlMap> List(const std::string& key);
  /// A required field of any kind, to be read with YamlValue's readers.
  YamlValue Value(const std::string& key);
  /// An optional field: nothing when absent.
  std::optional<YamlValue> Find(const std::string& key);
  /// A scalar or a non-empty list of them, as its items (a scalar is one item).
  std::vector<YamlValue> ScalarOrList(const std::string& key);
  /// Every field in the file's order, all marked read.
  std::vector<std::pair<std::string, YamlValue>> Entries();
  bool Has(const std::string& key) const;
  /// Throws if the mapping holds a field that was not read.
  void Finish() const;

  /// Fails at field `key` (its line when it is there, else the mapping's).
  [[noreturn]] void Fail(const std::string& key, const std::string& what) const;
  /// Fails with `problem`, its field a path below this mapping ("admittance.mass_kg"): named and
  /// placed at the deepest field of it the file has. A field in rad ("max_cone_rad",
  /// "max_speed_rad_per_s") is found as the file may give it, in deg. The problem's value, when
  /// the field is a scalar the file has, becomes its text as written.
  [[noreturn]] void Fail(const ConfigProblem& problem) const;
  /// Nothing when `check` holds no problem; else Fail(*check). How a reader applies a struct's
  /// Validate() where it read the struct.
  void Check(const ConfigCheck& check) const;
  /// Fails at the mapping itself ("field '<its path>': <what>").
  [[noreturn]] void FailHere(const std::string& what) const;

  const std::string& file() const { return file_; }
  const std::string& field() const { return path_; }
  int line() const;  ///< 1-based

  static constexpr double kInf = std::numeric_limits<double>::infinity();

 private:
  YAML::Node Get(const std::string& key);

  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::set<std::string> read_;
};

/// `path` as a file at `relative_to_file` writes it: absolute, or relative to that file's folder.
std::string ResolvePath(const std::string& relative_to_file, const std::string& path);

/// Parses a file; a syntax error becomes a ConfigError with the line.
YAML::Node LoadYamlFile(const std::string& path);
/// Parses YAML text, naming `source_name` where a syntax error would name the file.
YAML::Node ParseYaml(const std::string& text, const std::string& source_name);

}  // namespace ajar::config
