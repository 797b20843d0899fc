// The ranges file (random_mechanism_ranges.h): every field read into its place, every bad value a
// ConfigError naming file, line and field, the checks across fields, the same checks for ranges made
// in code, and the shipped file read once.
#include "ajar/scenario/random_mechanism_ranges.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "ajar/config/data_dir.h"
#include "ajar/config/world_file.h"
#include "ajar/scenario/random_mechanism.h"
#include "test_text.h"
#include "test_worlds.h"

namespace ajar::scenario {
namespace {

using test_support::Contains;
using test_support::ReplaceFirst;

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::string ShippedText() { return ReadText(sim::testing::SourcePath("worlds/random_mechanisms.yaml")); }

// 1-based line of the first occurrence of `needle` in `text`; 0 if there is none.
int LineOf(const std::string& text, const std::string& needle) {
  const std::size_t at = text.find(needle);
  if (at == std::string::npos) return 0;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

class RangesFileTest : public ::testing::Test {
 protected:
  void TearDown() override { std::filesystem::remove(path_); }

  // Writes `text` and reads it: the error's message, or a test failure if it reads.
  std::string ErrorOf(const std::string& text) {
    std::ofstream(path_) << text;
    try {
      LoadRandomMechanismRanges(path_);
    } catch (const ConfigError& e) {
      return e.what();
    }
    ADD_FAILURE() << "read without an error:\n" << text;
    return "";
  }

  // The shipped file with `from` replaced by `to` fails naming `field`, at the line of `at` (default:
  // of `to`), saying `what`.
  void ExpectError(const std::string& from, const std::string& to, const std::string& field,
                   const std::string& what, const std::string& at = "") {
    SCOPED_TRACE(from + " -> " + to);
    const std::string text = ReplaceFirst(ShippedText(), from, to);
    const std::string message = ErrorOf(text);
    const int line = LineOf(text, at.empty() ? to : at);
    ASSERT_GT(line, 0);
    EXPECT_TRUE(Contains(message, path_ + ":" + std::to_string(line) + ": field '" + field + "': "));
    EXPECT_TRUE(Contains(message, what));
  }

  // One file per test: CTest runs the cases as processes side by side (-j), and one case's
  // TearDown must not remove or overwrite the file another is reading.
  const std::string path_ =
      (std::filesystem::temp_directory_path() /
       ("ajar_ranges_test_" +
        std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + ".yaml"))
          .string();
};

// Every field a different value, each checked in its place: a field read into another's fails.
TEST_F(RangesFileTest, ReadsEveryFieldIntoItsPlace) {
  std::ofstream(path_) << R"(kinds:
  weight_side_door: 1
  weight_flap_door: 2
  weight_drawer: 3
  weight_sash: 4
  weight_crank: 5
  left_hinge_probability: 0.1
  hinge_below_probability: 0.2
placement:
  handle_distance_m: [0.41, 0.42]
  handle_height_m: [-0.43, 0.44]
  handle_azimuth_max_deg: 45
  front_yaw_max_deg: 46
  handle_proud_m: [0.047, 0.048]
  handle_bar_radius_m: 0.049
  handle_bar_length_m: [0.051, 0.052]
side_door:
  handle_radius_m: [0.61, 0.62]
  edge_margin_m: [0.063, 0.064]
  extent_along_hinge_m: [0.65, 0.66]
  thickness_m: 0.067
  mass_kg: [6.8, 6.9]
  damping_Nms_per_rad: [7.0, 7.1]
  friction_Nm: [7.2, 7.3]
  spring_Nm_per_rad: [7.4, 7.5]
  preload_Nm: [7.6, 7.7]
  target_deg: [78, 79]
  upper_beyond_target_deg: 80
flap_door:
  handle_radius_m: [0.81, 0.82]
  edge_margin_m: [0.083, 0.084]
  extent_along_hinge_m: [0.85, 0.86]
  thickness_m: 0.087
  mass_kg: [8.8, 8.9]
  damping_Nms_per_rad: [9.0, 9.1]
  friction_Nm: [9.2, 9.3]
  spring_Nm_per_rad: [9.4, 9.5]
  preload_Nm: [9.6, 9.7]
  target_deg: [98, 99]
  upper_beyond_target_deg: 100
drawer:
  depth_m: [1.01, 1.02]
  width_m: [1.03, 1.04]
  height_m: [1.05, 1.06]
  mass_kg: [10.7, 10.8]
  damping_Ns_per_m: [10.9, 11.0]
  friction_N: [11.1, 11.2]
  spring_N_per_m: [11.3, 11.4]
  preload_N: [11.5, 11.6]
  target_m: [1.17, 1.18]
  upper_beyond_target_m: 0.119
sash:
  depth_m: [1.21, 1.22]
  width_m: [1.23, 1.24]
  height_m: [1.25, 1.26]
  mass_kg: [12.7, 12.8]
  damping_Ns_per_m: [12.9, 13.0]
  friction_N: [13.1, 13.2]
  spring_N_per_m: [13.3, 13.4]
  preload_N: [13.5, 13.6]
  target_m: [1.37, 1.38]
  upper_beyond_target_m: 0.139
crank:
  radius_m: [0.141, 0.142]
  arm_width_m: 0.0143
  arm_thickness_m: 0.0144
  mass_kg: [14.5, 14.6]
  damping_Nms_per_rad: [14.7, 14.8]
  friction_Nm: [14.9, 15.0]
  target_turns: [1.51, 1.52]
  vertical_axis_probability: 0.153
task:
  initial_direction_max_error_deg: 15.4
  time_limit_base_s: 15.5
  time_limit_per_m_s: 15.6
checks:
  max_force_share: 0.157
  reach_margin_m: 0.158
  reach_path_step_deg: 15.9
  reach_path_step_m: 0.16
  base_clearance_m: 0.161
  max_attempts: 162
)";
  const RandomMechanismRanges r = LoadRandomMechanismRanges(path_);
  auto range = [](const Range& got, double min, double max) {
    return ::testing::AssertionResult(got.min == min && got.max == max)
           << "[" << got.min << ", " << got.max << "], expected [" << min << ", " << max << "]";
  };
  EXPECT_EQ(r.weight_side_door, 1);
  EXPECT_EQ(r.weight_flap_door, 2);
  EXPECT_EQ(r.weight_drawer, 3);
  EXPECT_EQ(r.weight_sash, 4);
  EXPECT_EQ(r.weight_crank, 5);
  EXPECT_EQ(r.left_hinge_probability, 0.1);
  EXPECT_EQ(r.hinge_below_probability, 0.2);
  EXPECT_TRUE(range(r.handle_distance_m, 0.41, 0.42));
  EXPECT_TRUE(range(r.handle_height_m, -0.43, 0.44));
  EXPECT_EQ(r.handle_azimuth_max_deg, 45);
  EXPECT_EQ(r.front_yaw_max_deg, 46);
  EXPECT_TRUE(range(r.handle_proud_m, 0.047, 0.048));
  EXPECT_EQ(r.handle_bar_radius_m, 0.049);
  EXPECT_TRUE(range(r.handle_bar_length_m, 0.051, 0.052));
  EXPECT_TRUE(range(r.side_door.handle_radius_m, 0.61, 0.62));
  EXPECT_TRUE(range(r.side_door.edge_margin_m, 0.063, 0.064));
  EXPECT_TRUE(range(r.side_door.extent_along_hinge_m, 0.65, 0.66));
  EXPECT_EQ(r.side_door.thickness_m, 0.067);
  EXPECT_TRUE(range(r.side_door.mass_kg, 6.8, 6.9));
  EXPECT_TRUE(range(r.side_door.damping_Nms_per_rad, 7.0, 7.1));
  EXPECT_TRUE(range(r.side_door.friction_Nm, 7.2, 7.3));
  EXPECT_TRUE(range(r.side_door.spring_Nm_per_rad, 7.4, 7.5));
  EXPECT_TRUE(range(r.side_door.preload_Nm, 7.6, 7.7));
  EXPECT_TRUE(range(r.side_door.target_deg, 78, 79));
  EXPECT_EQ(r.side_door.upper_beyond_target_deg, 80);
  EXPECT_TRUE(range(r.flap_door.handle_radius_m, 0.81, 0.82));
  EXPECT_TRUE(range(r.flap_door.edge_margin_m, 0.083, 0.084));
  EXPECT_TRUE(range(r.flap_door.extent_along_hinge_m, 0.85, 0.86));
  EXPECT_EQ(r.flap_door.thickness_m, 0.087);
  EXPECT_TRUE(range(r.flap_door.mass_kg, 8.8, 8.9));
  EXPECT_TRUE(range(r.flap_door.damping_Nms_per_rad, 9.0, 9.1));
  EXPECT_TRUE(range(r.flap_door.friction_Nm, 9.2, 9.3));
  EXPECT_TRUE(range(r.flap_door.spring_Nm_per_rad, 9.4, 9.5));
  EXPECT_TRUE(range(r.flap_door.preload_Nm, 9.6, 9.7));
  EXPECT_TRUE(range(r.flap_door.target_deg, 98, 99));
  EXPECT_EQ(r.flap_door.upper_beyond_target_deg, 100);
  EXPECT_TRUE(range(r.drawer.depth_m, 1.01, 1.02));
  EXPECT_TRUE(range(r.drawer.width_m, 1.03, 1.04));
  EXPECT_TRUE(range(r.drawer.height_m, 1.05, 1.06));
  EXPECT_TRUE(range(r.drawer.mass_kg, 10.7, 10.8));
  EXPECT_TRUE(range(r.drawer.damping_Ns_per_m, 10.9, 11.0));
  EXPECT_TRUE(range(r.drawer.friction_N, 11.1, 11.2));
  EXPECT_TRUE(range(r.drawer.spring_N_per_m, 11.3, 11.4));
  EXPECT_TRUE(range(r.drawer.preload_N, 11.5, 11.6));
  EXPECT_TRUE(range(r.drawer.target_m, 1.17, 1.18));
  EXPECT_EQ(r.drawer.upper_beyond_target_m, 0.119);
  EXPECT_TRUE(range(r.sash.depth_m, 1.21, 1.22));
  EXPECT_TRUE(range(r.sash.width_m, 1.23, 1.24));
  EXPECT_TRUE(range(r.sash.height_m, 1.25, 1.26));
  EXPECT_TRUE(range(r.sash.mass_kg, 12.7, 12.8));
  EXPECT_TRUE(range(r.sash.damping_Ns_per_m, 12.9, 13.0));
  EXPECT_TRUE(range(r.sash.friction_N, 13.1, 13.2));
  EXPECT_TRUE(range(r.sash.spring_N_per_m, 13.3, 13.4));
  EXPECT_TRUE(range(r.sash.preload_N, 13.5, 13.6));
  EXPECT_TRUE(range(r.sash.target_m, 1.37, 1.38));
  EXPECT_EQ(r.sash.upper_beyond_target_m, 0.139);
  EXPECT_TRUE(range(r.crank.radius_m, 0.141, 0.142));
  EXPECT_EQ(r.crank.arm_width_m, 0.0143);
  EXPECT_EQ(r.crank.arm_thickness_m, 0.0144);
  EXPECT_TRUE(range(r.crank.mass_kg, 14.5, 14.6));
  EXPECT_TRUE(range(r.crank.damping_Nms_per_rad, 14.7, 14.8));
  EXPECT_TRUE(range(r.crank.friction_Nm, 14.9, 15.0));
  EXPECT_TRUE(range(r.crank.target_turns, 1.51, 1.52));
  EXPECT_EQ(r.crank.vertical_axis_probability, 0.153);
  EXPECT_EQ(r.initial_direction_max_error_deg, 15.4);
  EXPECT_EQ(r.time_limit_base_s, 15.5);
  EXPECT_EQ(r.time_limit_per_m_s, 15.6);
  EXPECT_EQ(r.max_force_share, 0.157);
  EXPECT_EQ(r.reach_margin_m, 0.158);
  EXPECT_EQ(r.reach_path_step_deg, 15.9);
  EXPECT_EQ(r.reach_path_step_m, 0.16);
  EXPECT_EQ(r.base_clearance_m, 0.161);
  EXPECT_EQ(r.max_attempts, 162);
}

TEST_F(RangesFileTest, TheShippedRangesAreTheShippedFileReadOnce) {
  const RandomMechanismRanges& shipped = ShippedRandomMechanismRanges();
  EXPECT_EQ(&ShippedRandomMechanismRanges(), &shipped);  // kept, not read again
  EXPECT_EQ(ShippedRandomMechanismRangesPath(), config::DataDir() + "/random_mechanisms.yaml");
  // A few values as worlds/random_mechanisms.yaml writes them (all of them: ranges_readme_test).
  EXPECT_EQ(shipped.weight_side_door, 0.30);
  EXPECT_EQ(shipped.flap_door.handle_radius_m.max, 0.45);
  EXPECT_EQ(shipped.sash.depth_m.min, 0.02);
  EXPECT_EQ(shipped.crank.target_turns.min, 0.5);
  EXPECT_EQ(shipped.max_attempts, 200);
  EXPECT_EQ(shipped.Validate(), std::nullopt);
}

TEST_F(RangesFileTest, EveryBadValueNamesFileLineAndField) {
  ExpectError("mass_kg: [1.0, 6.0]", "mass_kg: [6.0, 1.0]", "side_door.mass_kg",
              "expected a range [min, max] with 0.001 <= min <= max <= 1000, got [6, 1]");
  ExpectError("mass_kg: [1.0, 6.0]", "mass_kg: [-1.0, 6.0]", "side_door.mass_kg", "0.001 <= min");
  ExpectError("target_m: [0.15, 0.30]", "target_m: [0.15, 0.30, 0.45]", "drawer.target_m",
              "expected a range [min, max], got a list of 3 numbers");
  ExpectError("target_m: [0.15, 0.30]", "target_m: [0.15]", "drawer.target_m", "a list of 1 number");
  ExpectError("radius_m: [0.08, 0.15]", "radius_m: 0.1", "crank.radius_m", "expected a list of numbers, got '0.1'");
  ExpectError("handle_height_m: [0.15, 0.75]", "handle_height_m: [0.15, .nan]", "placement.handle_height_m[1]",
              "finite");
  ExpectError("left_hinge_probability: 0.5", "left_hinge_probability: 1.5", "kinds.left_hinge_probability",
              "value 1.5 is out of range, expected in [0, 1]");
  ExpectError("front_yaw_max_deg: 20", "front_yaw_max_deg: twenty", "placement.front_yaw_max_deg",
              "expected a number, got 'twenty'");
  ExpectError("thickness_m: 0.02", "thickness_m: 0", "side_door.thickness_m", "expected in [0.001, 1]");
  ExpectError("max_attempts: 200", "max_attempts: 0", "checks.max_attempts",
              "value 0 is out of range, expected an integer in [1, 100000]");
  ExpectError("max_attempts: 200", "max_attempts: 2.5", "checks.max_attempts", "expected a whole number");
  ExpectError("  friction_N: [0.0, 4.0]", "  friction_N: [0.0, 4.0]\n  friction_Newton: 4", "sash.friction_Newton",
              "unknown field", "friction_Newton");
  ExpectError("checks:", "extra: 1\nchecks:", "extra", "unknown field");
}

TEST_F(RangesFileTest, AMissingFieldOrSectionNamesIt) {
  const std::string text = ShippedText();
  std::string message = ErrorOf(ReplaceFirst(text, "  base_clearance_m: 0.25", "  # no clearance"));
  EXPECT_TRUE(Contains(message, path_ + ":" + std::to_string(LineOf(text, "max_force_share")) +
                                    ": field 'checks.base_clearance_m': missing (required)"));
  message = ErrorOf(ReplaceFirst(text, "\nsash:", "\nsashes:"));
  EXPECT_TRUE(Contains(message, "field 'sash': missing (required)"));
  // An empty file has no line to name.
  EXPECT_TRUE(Contains(ErrorOf(""), path_ + ": field '<top>': expected a mapping of fields, got nothing"));
  EXPECT_TRUE(Contains(ErrorOf("kinds: [1, 2]\n"), "field 'kinds': expected a mapping of fields, got a list"));
  std::filesystem::remove(path_);
  EXPECT_THROW(LoadRandomMechanismRanges(path_), ConfigError);
}

TEST_F(RangesFileTest, TheChecksAcrossFieldsNameTheirField) {
  // No kind to draw.
  std::string text = ShippedText();
  for (const char* kind : {"side_door", "flap_door", "drawer", "sash", "crank"}) {
    const std::string field = std::string("weight_") + kind + ": ";
    const std::size_t at = text.find(field) + field.size();
    text.replace(at, text.find(' ', at) - at, "0");
  }
  EXPECT_TRUE(Contains(ErrorOf(text), path_ + ":" + std::to_string(LineOf(text, "\nkinds:") + 1) +
                                          ": field 'kinds': expected at least one kind with a weight > 0"));
  // One kind is enough.
  text = ReplaceFirst(text, "weight_sash: 0", "weight_sash: 0.15");
  std::ofstream(path_) << text;
  EXPECT_EQ(LoadRandomMechanismRanges(path_).weight_sash, 0.15);

  // A hinge on the front face lies behind the handle: every door handle radius above the proud.
  ExpectError("handle_radius_m: [0.25, 0.45]", "handle_radius_m: [0.07, 0.45]", "flap_door.handle_radius_m",
              "expected a minimum above placement.handle_proud_m's maximum 0.07");
  ExpectError("handle_proud_m: [0.04, 0.07]", "handle_proud_m: [0.04, 0.30]", "side_door.handle_radius_m",
              "maximum 0.3 (the handle stands proud of a hinge on the panel's front face), got [0.25, 0.6]",
              "handle_radius_m: [0.25, 0.60]");
  // Some time to open it.
  text = ReplaceFirst(ReplaceFirst(ShippedText(), "time_limit_base_s: 5 ", "time_limit_base_s: 0 "),
                      "time_limit_per_m_s: 20", "time_limit_per_m_s: 0");
  EXPECT_TRUE(Contains(ErrorOf(text), path_ + ":" + std::to_string(LineOf(text, "time_limit_base_s")) +
                                          ": field 'task.time_limit_base_s': expected a positive time limit"));
}

// Ranges made in code go through the file's checks where they enter DrawRandomMechanism.
TEST(RandomMechanismRangesTest, RangesMadeInCodeAreCheckedAsAFileIs) {
  const config::WorldSpec world = config::LoadWorldFile(sim::testing::DefaultWorldPath());
  auto error_of = [&world](const RandomMechanismRanges& r) -> std::string {
    try {
      DrawRandomMechanism(0, r, world);
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "no error";
  };
  RandomMechanismRanges r = ShippedRandomMechanismRanges();
  r.side_door.mass_kg = {3, 1};
  EXPECT_EQ(error_of(r), "random mechanism ranges: field 'side_door.mass_kg': expected a range [min, max] "
                         "with 0.001 <= min <= max <= 1000, got [3, 1]");
  r = ShippedRandomMechanismRanges();
  r.hinge_below_probability = 1.5;
  EXPECT_EQ(error_of(r), "random mechanism ranges: field 'kinds.hinge_below_probability': value 1.5 is out "
                         "of range, expected in [0, 1]");
  r.hinge_below_probability = std::nan("");
  EXPECT_TRUE(Contains(error_of(r), "field 'kinds.hinge_below_probability': value nan is out of range"));
  r = ShippedRandomMechanismRanges();
  r.max_attempts = 0;
  EXPECT_TRUE(Contains(error_of(r), "field 'checks.max_attempts': value 0 is out of range"));
  r = ShippedRandomMechanismRanges();
  r.weight_side_door = r.weight_flap_door = r.weight_drawer = r.weight_sash = r.weight_crank = 0;
  EXPECT_EQ(error_of(r), "random mechanism ranges: field 'kinds': expected at least one kind with a weight > 0");
  r.weight_crank = 1;
  EXPECT_EQ(r.Validate(), std::nullopt);
  r.side_door.handle_radius_m.min = r.handle_proud_m.max;
  EXPECT_TRUE(Contains(error_of(r), "field 'side_door.handle_radius_m': expected a minimum above"));
  r = ShippedRandomMechanismRanges();
  r.time_limit_base_s = r.time_limit_per_m_s = 0;
  EXPECT_TRUE(Contains(error_of(r), "field 'task.time_limit_base_s': expected a positive time limit"));
  r.time_limit_per_m_s = 1;
  EXPECT_EQ(r.Validate(), std::nullopt);
}

}  // namespace
}  // namespace ajar::scenario
