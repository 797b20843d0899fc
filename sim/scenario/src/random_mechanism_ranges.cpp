// The ranges file (random_mechanism_ranges.h): one list of the fields with their valid intervals
// (VisitFields), read through by the file reader and checked through by
// RandomMechanismRanges::Validate, the one check both a file and ranges made in code go through.
#include "ajar/scenario/random_mechanism_ranges.h"

#include <climits>
#include <map>
#include <optional>
#include <vector>

#include "ajar/config/data_dir.h"
#include "ajar/config/yaml_reader.h"
#include "ajar/controller/config_error.h"
#include "text.h"

namespace ajar::scenario {
namespace {

using internal::Num;
using internal::RangeText;

template <class Door, class Visitor>
void VisitDoor(Door& d, Visitor& v) {
  v.Interval("handle_radius_m", d.handle_radius_m, 0.01, 5);
  v.Interval("edge_margin_m", d.edge_margin_m, 0.001, 1);
  v.Interval("extent_along_hinge_m", d.extent_along_hinge_m, 0.01, 5);
  v.Value("thickness_m", d.thickness_m, 0.001, 1);
  v.Interval("mass_kg", d.mass_kg, 0.001, 1000);
  v.Interval("damping_Nms_per_rad", d.damping_Nms_per_rad, 0, 1e4);
  v.Interval("friction_Nm", d.friction_Nm, 0, 1e4);
  v.Interval("spring_Nm_per_rad", d.spring_Nm_per_rad, 0, 1e4);
  v.Interval("preload_Nm", d.preload_Nm, 0, 1e4);
  v.Interval("target_deg", d.target_deg, 1e-3, 180);
  v.Value("upper_beyond_target_deg", d.upper_beyond_target_deg, 0, 180);
}

template <class Drawer, class Visitor>
void VisitDrawer(Drawer& d, Visitor& v) {
  v.Interval("depth_m", d.depth_m, 0.001, 10);
  v.Interval("width_m", d.width_m, 0.001, 10);
  v.Interval("height_m", d.height_m, 0.001, 10);
  v.Interval("mass_kg", d.mass_kg, 0.001, 1000);
  v.Interval("damping_Ns_per_m", d.damping_Ns_per_m, 0, 1e4);
  v.Interval("friction_N", d.friction_N, 0, 1e4);
  v.Interval("spring_N_per_m", d.spring_N_per_m, 0, 1e5);
  v.Interval("preload_N", d.preload_N, 0, 1e4);
  v.Interval("target_m", d.target_m, 1e-3, 4);
  v.Value("upper_beyond_target_m", d.upper_beyond_target_m, 0, 1);
}

// Every field, in file order: its section, its name and the closed interval it must lie in (a
// range: min <= max within it). Ranges is RandomMechanismRanges or its const; the visitor has
// Section(name), Value(name, double, lo, hi), Interval(name, Range, lo, hi), Count(name, int, lo, hi).
template <class Ranges, class Visitor>
void VisitFields(Ranges& r, Visitor& v) {
  v.Section("kinds");
  v.Value("weight_side_door", r.weight_side_door, 0, 1e6);
  v.Value("weight_flap_door", r.weight_flap_door, 0, 1e6);
  v.Value("weight_drawer", r.weight_drawer, 0, 1e6);
  v.Value("weight_sash", r.weight_sash, 0, 1e6);
  v.Value("weight_crank", r.weight_crank, 0, 1e6);
  v.Value("left_hinge_probability", r.left_hinge_probability, 0, 1);
  v.Value("hinge_below_probability", r.hinge_below_probability, 0, 1);
  v.Section("placement");
  v.Interval("handle_distance_m", r.handle_distance_m, 0, 10);
  v.Interval("handle_height_m", r.handle_height_m, -10, 10);
  v.Value("handle_azimuth_max_deg", r.handle_azimuth_max_deg, 0, 180);
  v.Value("front_yaw_max_deg", r.front_yaw_max_deg, 0, 90);
  v.Interval("handle_proud_m", r.handle_proud_m, 0.005, 1);
  v.Value("handle_bar_radius_m", r.handle_bar_radius_m, 0.001, 0.1);
  v.Interval("handle_bar_length_m", r.handle_bar_length_m, 0.001, 1);
  v.Section("side_door");
  VisitDoor(r.side_door, v);
  v.Section("flap_door");
  VisitDoor(r.flap_door, v);
  v.Section("drawer");
  VisitDrawer(r.drawer, v);
  v.Section("sash");
  VisitDrawer(r.sash, v);
  v.Section("crank");
  v.Interval("radius_m", r.crank.radius_m, 0.01, 5);
  v.Value("arm_width_m", r.crank.arm_width_m, 0.001, 1);
  v.Value("arm_thickness_m", r.crank.arm_thickness_m, 0.001, 1);
  v.Interval("mass_kg", r.crank.mass_kg, 0.001, 1000);
  v.Interval("damping_Nms_per_rad", r.crank.damping_Nms_per_rad, 0, 1e4);
  v.Interval("friction_Nm", r.crank.friction_Nm, 0, 1e4);
  v.Interval("target_turns", r.crank.target_turns, 1e-3, 100);
  v.Value("vertical_axis_probability", r.crank.vertical_axis_probability, 0, 1);
  v.Section("task");
  v.Value("initial_direction_max_error_deg", r.initial_direction_max_error_deg, 0, 180);
  v.Value("time_limit_base_s", r.time_limit_base_s, 0, 3600);
  v.Value("time_limit_per_m_s", r.time_limit_per_m_s, 0, 3600);
  v.Section("checks");
  v.Value("max_force_share", r.max_force_share, 0, 1);
  v.Value("reach_margin_m", r.reach_margin_m, 0, 1);
  v.Value("reach_path_step_deg", r.reach_path_step_deg, 0.1, 180);
  v.Value("reach_path_step_m", r.reach_path_step_m, 0.001, 1);
  v.Value("base_clearance_m", r.base_clearance_m, 0, 10);
  v.Count("max_attempts", r.max_attempts, 1, 100000);
}

std::string Bounds(double lo, double hi) { return "[" + Num(lo) + ", " + Num(hi) + "]"; }

// The first field outside its interval, in file order.
class BoundsCheck {
 public:
  void Section(const char* name) { section_ = name; }
  void Value(const char* key, double value, double lo, double hi) {
    if (!problem && !(lo <= value && value <= hi))
      Set(key, Num(value), "in " + Bounds(lo, hi),
          "value " + Num(value) + " is out of range, expected in " + Bounds(lo, hi));
  }
  void Interval(const char* key, const Range& range, double lo, double hi) {
    if (!problem && !(lo <= range.min && range.min <= range.max && range.max <= hi)) {
      const std::string expected =
          "a range [min, max] with " + Num(lo) + " <= min <= max <= " + Num(hi);
      Set(key, RangeText(range), expected, "expected " + expected + ", got " + RangeText(range));
    }
  }
  void Count(const char* key, int value, int lo, int hi) {
    if (!problem && !(lo <= value && value <= hi))
      Set(key, std::to_string(value), "an integer in " + Bounds(lo, hi),
          "value " + std::to_string(value) + " is out of range, expected an integer in " +
              Bounds(lo, hi));
  }

  ConfigCheck problem;

 private:
  void Set(const char* key, std::string value, std::string expected, std::string what) {
    problem =
        ConfigProblem{section_ + "." + key, std::move(value), std::move(expected), std::move(what)};
  }
  std::string section_;
};

// The checks across fields.
ConfigCheck CrossFieldProblem(const RandomMechanismRanges& r) {
  if (!(r.weight_side_door > 0 || r.weight_flap_door > 0 || r.weight_drawer > 0 ||
        r.weight_sash > 0 || r.weight_crank > 0))
    return ConfigProblem{"kinds", "", "at least one kind with a weight > 0",
                         "expected at least one kind with a weight > 0"};
  for (const auto& [door, name] :
       {std::pair{&r.side_door, "side_door"}, std::pair{&r.flap_door, "flap_door"}}) {
    if (!(door->handle_radius_m.min > r.handle_proud_m.max)) {
      const std::string expected =
          "a minimum above placement.handle_proud_m's maximum " + Num(r.handle_proud_m.max);
      return ConfigProblem{std::string(name) + ".handle_radius_m", RangeText(door->handle_radius_m),
                           expected,
                           "expected " + expected +
                               " (the handle stands proud of a hinge on the panel's front face), "
                               "got " + RangeText(door->handle_radius_m)};
    }
  }
  if (!(r.time_limit_base_s > 0 || r.time_limit_per_m_s > 0))
    return ConfigProblem{"task.time_limit_base_s", "",
                         "time_limit_base_s or time_limit_per_m_s above 0",
                         "expected a positive time limit: time_limit_base_s or time_limit_per_m_s "
                         "above 0"};
  return std::nullopt;
}

// A range in a file: [min, max], two finite numbers (checked against its interval with the rest).
Range ReadRange(config::YamlMap& map, const std::string& key) {
  const std::vector<double> values = map.Numbers(key);
  if (values.size() != 2)
    map.Fail(key, "expected a range [min, max], got a list of " + std::to_string(values.size()) +
                      " number" + (values.size() == 1 ? "" : "s"));
  return {values[0], values[1]};
}

// Reads the fields of a file into the struct: types, missing and unknown fields here; the values'
// check afterwards (RandomMechanismRanges::Validate), placed at their line by YamlMap::Check.
class FileReader {
 public:
  explicit FileReader(config::YamlMap* top) : top_(top) {}

  void Section(const char* name) {
    FinishSection();
    current_ = &sections_.emplace(name, top_->Map(name)).first->second;
  }
  void Value(const char* key, double& value, double, double) { value = current_->Number(key); }
  void Interval(const char* key, Range& range, double, double) {
    range = ReadRange(*current_, key);
  }
  void Count(const char* key, int& value, int, int) {
    value = current_->Integer(key, INT_MIN, INT_MAX);
  }

  void Finish() {
    FinishSection();
    top_->Finish();
  }

 private:
  // An unknown field of a section is reported before the fields of the next are read: in file order.
  void FinishSection() {
    if (current_ != nullptr) current_->Finish();
  }

  config::YamlMap* top_;
  std::map<std::string, config::YamlMap> sections_;
  config::YamlMap* current_ = nullptr;
};

// The list of the fields.
class FieldList {
 public:
  void Section(const char* name) { section_ = name; }
  void Value(const char* key, double, double lo, double hi) {
    Add(key, RangesField::Kind::kNumber, lo, hi);
  }
  void Interval(const char* key, const Range&, double lo, double hi) {
    Add(key, RangesField::Kind::kRange, lo, hi);
  }
  void Count(const char* key, int, int lo, int hi) {
    Add(key, RangesField::Kind::kInteger, lo, hi);
  }

  std::vector<RangesField> fields;

 private:
  void Add(const char* key, RangesField::Kind kind, double lo, double hi) {
    fields.push_back({section_, key, kind, lo, hi});
  }
  std::string section_;
};

}  // namespace

std::vector<RangesField> RandomMechanismRangesFields() {
  const RandomMechanismRanges any;
  FieldList list;
  VisitFields(any, list);
  return list.fields;
}

RandomMechanismRanges LoadRandomMechanismRanges(const std::string& path) {
  config::YamlMap top(config::LoadYamlFile(path), path, "");
  RandomMechanismRanges ranges;
  FileReader reader(&top);
  VisitFields(ranges, reader);
  reader.Finish();
  top.Check(ranges.Validate());
  return ranges;
}

std::string ShippedRandomMechanismRangesPath() {
  return config::DataDir() + "/random_mechanisms.yaml";
}

const RandomMechanismRanges& ShippedRandomMechanismRanges() {
  static const RandomMechanismRanges shipped =
      LoadRandomMechanismRanges(ShippedRandomMechanismRangesPath());
  return shipped;
}

ConfigCheck RandomMechanismRanges::Validate() const {
  BoundsCheck bounds;
  VisitFields(*this, bounds);
  if (bounds.problem) return bounds.problem;
  return CrossFieldProblem(*this);
}

}  // namespace ajar::scenario
