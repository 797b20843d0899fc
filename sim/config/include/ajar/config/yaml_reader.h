#pragma once
// A checked view of a YAML mapping: every read names the file, line and field on failure, and
// Finish() rejects fields that were never read (a misspelt field is an error, not a silent default).
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "ajar/config/world_file.h"

namespace ajar::config {

class YamlMap {
 public:
  YamlMap(YAML::Node node, std::string file, std::string field_path);

  /// Reads and checks a scalar or vector field. min/max bound every number (inclusive).
  double Number(const std::string& key, double min = -kInf, double max = kInf);
  int Integer(const std::string& key, int min, int max);
  std::string String(const std::string& key);
  /// `true` or `false`.
  bool Boolean(const std::string& key);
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
  std::vector<YamlMap> List(const std::string& key);
  bool Has(const std::string& key) const;
  /// Throws if the mapping holds a field that was not read.
  void Finish() const;

  [[noreturn]] void Fail(const std::string& key, const std::string& what) const;
  const std::string& file() const { return file_; }

  static constexpr double kInf = std::numeric_limits<double>::infinity();

 private:
  YAML::Node Get(const std::string& key);
  [[noreturn]] void FailAt(const YAML::Node& node, const std::string& key,
                           const std::string& what) const;
  double ToNumber(const YAML::Node& node, const std::string& key, double min, double max) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::set<std::string> read_;
};

/// Parses a file; a syntax error becomes a ConfigError with the line.
YAML::Node LoadYamlFile(const std::string& path);

}  // namespace ajar::config
