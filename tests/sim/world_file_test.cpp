#include "ajar/sim/world_file.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>

#include "test_worlds.h"

namespace ajar::sim {
namespace {

using testing::DefaultWorldPath;
using testing::SourcePath;

TEST(WorldFileTest, ReadsTheDefaultWorld) {
  const WorldSpec world = LoadWorldFile(DefaultWorldPath());
  ASSERT_EQ(world.mechanisms.size(), 3u);
  EXPECT_EQ(world.mechanisms[0].name, "cupboard_door");
  EXPECT_EQ(world.mechanisms[0].type, MechanismSpec::Type::kRevolute);
  EXPECT_NEAR(world.mechanisms[0].target, 80.0 * M_PI / 180.0, 1e-12);  // target_deg: 80
  EXPECT_DOUBLE_EQ(world.mechanisms[1].target, 0.30);
  EXPECT_DOUBLE_EQ(world.mechanisms[2].mass_kg, 5.0);
  EXPECT_EQ(world.mechanisms[2].axis_W, Eigen::Vector3d::UnitZ());
  EXPECT_DOUBLE_EQ(world.time_step_s, 0.001);
  EXPECT_EQ(world.robot.seed_posture_rad.size(), 7u);
  EXPECT_NEAR(world.robot.seed_posture_rad[1], 40.0 * M_PI / 180.0, 1e-12);
  EXPECT_TRUE(std::filesystem::exists(world.robot.urdf_path)) << world.robot.urdf_path;
  // The parameter file the world names.
  EXPECT_EQ(world.params.estimator.window_size, 100);
  EXPECT_DOUBLE_EQ(world.params.estimator.deadband_m_per_s, 0.003);
  EXPECT_DOUBLE_EQ(world.params.joint.kappa_d_N_per_s, 200);
  EXPECT_DOUBLE_EQ(world.params.joint.force_limit.limit_N, 60);
  EXPECT_DOUBLE_EQ(world.params.follow.force_limit.limit_N, 60);  // one limit for both laws
  EXPECT_DOUBLE_EQ(world.params.stiffness_Nm_per_rad, 500);
  EXPECT_TRUE(world.params.startup_search.enabled);
  EXPECT_NEAR(world.params.startup_search.max_cone_rad, 150 * M_PI / 180, 1e-12);
  EXPECT_NEAR(world.params.startup_search.cone_rate_rad_per_s, 10 * M_PI / 180, 1e-12);
  EXPECT_EQ(world.FindMechanism("sash"), 2);
  EXPECT_FALSE(world.FindMechanism("oven"));
}

// Writes the default world with one text substitution into a temporary file and loads it,
// returning the error message ("" if it loaded).
class BadWorldTest : public ::testing::Test {
 protected:
  std::string LoadWith(const std::string& from, const std::string& to) {
    std::ifstream in(DefaultWorldPath());
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << "test setup: '" << from << "' not in the default world";
    if (at != std::string::npos) text.replace(at, from.size(), to);
    // Written to a temporary directory, so the world's relative paths are made absolute.
    for (const std::string& key : {std::string("urdf: "), std::string("params: ")}) {
      const auto k = text.find(key);
      if (k != std::string::npos) text.insert(k + key.size(), SourcePath("worlds") + "/");
    }
    text_ = text;
    path_ = (std::filesystem::temp_directory_path() /
             ("ajar_bad_world_" +
              std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + ".yaml"))
                .string();
    std::ofstream(path_) << text;
    try {
      LoadWorldFile(path_);
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  }
  void TearDown() override { std::filesystem::remove(path_); }
  /// 1-based line of the first occurrence of `needle` in the file as written.
  int LineOf(const std::string& needle) const {
    const auto at = text_.find(needle);
    EXPECT_NE(at, std::string::npos) << needle;
    return 1 + static_cast<int>(std::count(text_.begin(), text_.begin() + static_cast<long>(at), '\n'));
  }
  std::string path_;
  std::string text_;
};

// Every message: "<file>:<line>: field '<path>': <what>".
void ExpectMessage(const std::string& message, const std::string& file, int line,
                   const std::string& field, const std::string& what) {
  EXPECT_NE(message.find(file + ":" + std::to_string(line) + ":"), std::string::npos) << message;
  EXPECT_NE(message.find("field '" + field + "'"), std::string::npos) << message;
  EXPECT_NE(message.find(what), std::string::npos) << message;
}

TEST_F(BadWorldTest, UnknownField) {
  const std::string msg = LoadWith("    mass_kg: 3.0\n    damping_Nms", "    mass_kg: 3.0\n    colour: red\n    damping_Nms");
  ExpectMessage(msg, path_, LineOf("colour"), "mechanisms[0].colour", "unknown field");
}

TEST_F(BadWorldTest, MissingField) {
  const std::string msg = LoadWith("    mass_kg: 3.0\n    damping_Nms", "    damping_Nms");
  ExpectMessage(msg, path_, LineOf("name: cupboard_door"), "mechanisms[0].mass_kg", "missing");
}

TEST_F(BadWorldTest, WrongType) {
  const std::string msg = LoadWith("    mass_kg: 3.0\n    damping_Nms", "    mass_kg: heavy\n    damping_Nms");
  ExpectMessage(msg, path_, LineOf("mass_kg: heavy"), "mechanisms[0].mass_kg", "expected a number, got 'heavy'");
}

TEST_F(BadWorldTest, OutOfRange) {
  const std::string msg = LoadWith("    mass_kg: 3.0\n    damping_Nms", "    mass_kg: -3.0\n    damping_Nms");
  ExpectMessage(msg, path_, LineOf("-3.0"), "mechanisms[0].mass_kg", "out of range");
}

TEST_F(BadWorldTest, NotANumber) {
  const std::string msg = LoadWith("time_step_s: 0.001", "time_step_s: .nan");
  ExpectMessage(msg, path_, LineOf(".nan"), "time_step_s", "finite");
}

TEST_F(BadWorldTest, InfiniteValue) {
  const std::string msg = LoadWith("time_step_s: 0.001", "time_step_s: .inf");
  ExpectMessage(msg, path_, LineOf(".inf"), "time_step_s", "finite");
}

TEST_F(BadWorldTest, AngleWithoutUnit) {
  const std::string msg = LoadWith("    lower_deg: 0\n    upper_deg: 120", "    lower_deg: 0\n    upper: 2.0");
  EXPECT_NE(msg.find("field 'mechanisms[0].upper'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'upper_deg' or 'upper_rad'"), std::string::npos) << msg;
}

TEST_F(BadWorldTest, VectorOfWrongLength) {
  const std::string msg = LoadWith("handle_m: [0.75, 0.0, 0.55]", "handle_m: [0.75, 0.0]");
  ExpectMessage(msg, path_, LineOf("[0.75, 0.0]"), "mechanisms[0].handle_m", "expected a list of 3 numbers");
}

TEST_F(BadWorldTest, TargetBeyondTheJointLimit) {
  const std::string msg = LoadWith("target_m: 0.30", "target_m: 0.50");
  EXPECT_NE(msg.find("field 'mechanisms[1].task.target_m'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("out of range"), std::string::npos) << msg;
}

TEST_F(BadWorldTest, UnknownMechanismType) {
  const std::string msg = LoadWith("type: revolute", "type: hinge");
  ExpectMessage(msg, path_, LineOf("type: hinge"), "mechanisms[0].type", "expected 'revolute' or 'prismatic'");
}

TEST_F(BadWorldTest, DuplicateMechanismName) {
  const std::string msg = LoadWith("name: drawer ", "name: sash ");
  EXPECT_NE(msg.find("used twice"), std::string::npos) << msg;
}

TEST_F(BadWorldTest, InvalidYaml) {
  const std::string msg = LoadWith("time_step_s: 0.001", "time_step_s: [0.001");
  EXPECT_NE(msg.find("not valid YAML"), std::string::npos) << msg;
  EXPECT_NE(msg.find(path_ + ":"), std::string::npos) << msg;
}

TEST_F(BadWorldTest, MissingParamsFile) {
  const std::string msg = LoadWith("params: params/default.yaml", "params: params/nowhere.yaml");
  EXPECT_NE(msg.find("nowhere.yaml: cannot open file"), std::string::npos) << msg;
}

TEST(ParamsFileTest, RejectsAnUnknownFallback) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "ajar_bad_params_test.yaml").string();
  {
    std::ifstream in(SourcePath("worlds/params/default.yaml"));
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    text.replace(text.find("fallback: last_valid"), 20, "fallback: newest");
    std::ofstream(path) << text;
  }
  try {
    LoadParamsFile(path);
    ADD_FAILURE() << "accepted fallback: newest";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("field 'estimator.fallback'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'last_valid' or 'initial_axis'"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace ajar::sim
