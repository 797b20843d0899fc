// The trace file of `ajar run --trace` (sim/episode/src/trace_writer.cpp), byte by byte: the
// '# key: value' header lines, the column names with their frames and units, one row of a step
// built by hand, the footer, and what an episode without a step or an unwritable path gives.
#include "ajar/sim/trace_writer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "ajar/sim/episode.h"

namespace ajar::sim {
namespace {

using config::MechanismSpec;
using config::WorldSpec;
using robot::ControllerFactory;
using robot::ControllerTelemetry;
using robot::RobotState;

// The column names for a two-joint arm, as the readers (bench/plot/ajar_plot.py, `ajar replay`)
// look them up: a name, its frame where it has one, its unit where it is not obvious.
constexpr char kTwoJointColumns[] =
    "time_s,opening,"
    "f_WH_N_x,f_WH_N_y,f_WH_N_z,tangent_W_x,tangent_W_y,tangent_W_z,p_WH_m_x,p_WH_m_y,p_WH_m_z,"
    "d_hat_W_x,d_hat_W_y,d_hat_W_z,explore_W_x,explore_W_y,explore_W_z,"
    "f_hat_WE_N_x,f_hat_WE_N_y,f_hat_WE_N_z,exploration_scale,searching,"
    "q0_rad,q1_rad,q_d0_rad,q_d1_rad,base_x_m,base_y_m,base_yaw_rad,quality,min_zone_distance_m,"
    "base_command_W_x,base_command_W_y,base_command_W_z,"
    "quality_gradient_x,quality_gradient_y,quality_gradient_z,estimate_valid\n";

std::string TracePath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("ajar_trace_writer_" + name + ".csv")).string();
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// A world with one mechanism and a stationary arm, enough for Describe: nothing is loaded.
WorldSpec OneMechanismWorld(MechanismSpec::Type type, double target) {
  WorldSpec world;
  world.path = "/worlds/sub/../hand.yaml";
  world.params_path = "/worlds/params/hand.yaml";
  MechanismSpec mechanism;
  mechanism.name = "slide";
  mechanism.type = type;
  mechanism.target = target;
  world.mechanisms.push_back(mechanism);
  return world;
}

// A controller of one's own, as EpisodeController returns it unchanged (never made here).
EpisodeOptions CustomController(const std::string& name, std::optional<double> force_limit_N) {
  EpisodeOptions options;
  options.custom_controller = ControllerFactory{
      name, force_limit_N,
      [](const robot::ControllerContext&) -> std::unique_ptr<robot::RobotController> { return nullptr; }};
  return options;
}

TEST(TraceWriterTest, TheHeaderSaysWhatTheTraceIsOfAndAnEpisodeWithoutAStepStillNamesTheColumns) {
  const std::string path = TracePath("header");
  {
    TraceWriter writer(path, 2);
    writer.Describe(OneMechanismWorld(MechanismSpec::Type::kPrismatic, 0.25), 0,
                    CustomController("my_pull", 42.5));
    writer.DescribeExtra("random_mechanism_seed", "12");
    EpisodeResult result;
    result.success = false;
    result.reason = "no-path";
    result.time_s = 0;
    writer.Finish(result);
  }
  // The world's path normalised ("sub/.." gone); a slide's opening in m; the force limit with
  // %.9g; no base; the column names after the header although no row came, then the footer.
  EXPECT_EQ(ReadFile(path), std::string("# world: /worlds/hand.yaml\n"
                                        "# params: /worlds/params/hand.yaml\n"
                                        "# mechanism: slide\n"
                                        "# controller: my_pull\n"
                                        "# opening_unit: m\n"
                                        "# target: 0.25\n"
                                        "# force_limit_N: 42.5\n"
                                        "# has_base: 0\n"
                                        "# random_mechanism_seed: 12\n") +
                                kTwoJointColumns +
                                "# success: 0\n# reason: no-path\n# time_s: 0.000000\n");
  std::filesystem::remove(path);
}

// A relative world path is made absolute against the working folder (`ajar replay` opens it from
// anywhere); a rotating mechanism's opening is in rad; a controller without a stated limit has no
// force_limit_N line; a mobile robot has a base.
TEST(TraceWriterTest, RelativePathsBecomeAbsoluteAndAbsentFieldsAreLeftOut) {
  WorldSpec world = OneMechanismWorld(MechanismSpec::Type::kRevolute, 1.5707963267948966);
  world.path = "relative/world.yaml";
  world.robot.mobile_base = robot::MobileBaseSpec{};
  const std::string path = TracePath("relative");
  {
    TraceWriter writer(path, 2);
    writer.Describe(world, 0, CustomController("hold", std::nullopt));
  }
  const std::string absolute =
      (std::filesystem::current_path() / "relative/world.yaml").lexically_normal().string();
  EXPECT_EQ(ReadFile(path), "# world: " + absolute +
                                "\n"
                                "# params: /worlds/params/hand.yaml\n"
                                "# mechanism: slide\n"
                                "# controller: hold\n"
                                "# opening_unit: rad\n"
                                "# target: 1.57079633\n"
                                "# has_base: 1\n" +
                                std::string(kTwoJointColumns));  // the destructor names them
  std::filesystem::remove(path);
}

// One step as an episode hands it over: every field has its own value, so a column written in the
// wrong place shows. Times with %.6f, the exploration scale with %.6g, everything else with %.9g.
TEST(TraceWriterTest, ARowHoldsEveryFieldOfTheStepInColumnOrder) {
  RobotState state;
  state.q.resize(2);
  state.q << 0.5, -1.25;
  ControllerTelemetry t;
  t.q_d.resize(2);
  t.q_d << 0.5078125, -1.2421875;
  t.d_hat_W = Eigen::Vector3d(0, 1, 0);
  t.explore_W = Eigen::Vector3d(0.6, 0.8, 0);
  t.f_hat_WE = Eigen::Vector3d(3, -4, 12);
  t.exploration_scale = 0.123456789;  // %.6g: 0.123457
  t.searching = true;
  t.estimate_valid = true;
  t.quality = -0.0625;
  t.min_zone_distance_m = 0.375;
  t.base_command_W = Eigen::Vector3d(0.01, -0.02, 0.03);
  t.quality_gradient = Eigen::Vector3d(-1, 2, -3);
  StepSample s;
  s.time_s = 0.0125;
  s.opening = 0.123456789012;  // %.9g: 0.123456789
  s.f_WH = Eigen::Vector3d(1.5, -2, 0.25);
  s.tangent_W = Eigen::Vector3d(-1, 0, 0);
  s.p_WH = Eigen::Vector3d(0.75, 0.125, 1.0625);
  // The platform at (0.4, -0.2) turned by 0.5 rad: the row's yaw is atan2 of its x axis.
  s.X_WP = Eigen::Translation3d(0.4, -0.2, 0) * Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ());
  s.state = &state;
  s.telemetry = &t;

  const std::string path = TracePath("row");
  {
    TraceWriter writer(path, 2);
    writer.Write(s);
    // A controller of one's own that leaves q_d unset: its columns are nan; nothing else changes.
    ControllerTelemetry bare = t;
    bare.q_d.resize(0);
    bare.searching = false;
    bare.estimate_valid = false;
    s.telemetry = &bare;
    s.time_s = 0.0135;
    writer.Write(s);
    EpisodeResult result;
    result.success = true;
    result.reason = "diverged: joint 2\nbeyond its speed";  // one line in the footer
    result.time_s = 1.2345678;
    writer.Finish(result);
  }
  const std::string rest = "0.75,0.125,1.0625,0,1,0,0.6,0.8,0,3,-4,12,0.123457,";
  EXPECT_EQ(ReadFile(path),
            std::string(kTwoJointColumns) +
                "0.012500,0.123456789,1.5,-2,0.25,-1,0,0," + rest +
                "1,0.5,-1.25,0.5078125,-1.2421875,0.4,-0.2,0.5,-0.0625,0.375,0.01,-0.02,0.03,"
                "-1,2,-3,1\n"
                "0.013500,0.123456789,1.5,-2,0.25,-1,0,0," + rest +
                "0,0.5,-1.25,nan,nan,0.4,-0.2,0.5,-0.0625,0.375,0.01,-0.02,0.03,-1,2,-3,0\n"
                "# success: 1\n# reason: diverged: joint 2 beyond its speed\n# time_s: 1.234568\n");
  std::filesystem::remove(path);
}

// The joint columns follow the arm: one q and one q_d column per joint, numbered from 0.
TEST(TraceWriterTest, TheJointColumnsFollowTheNumberOfJoints) {
  const std::string path = TracePath("seven");
  { TraceWriter writer(path, 7); }
  const std::string text = ReadFile(path);
  EXPECT_NE(text.find(",searching,q0_rad,q1_rad,q2_rad,q3_rad,q4_rad,q5_rad,q6_rad,q_d0_rad,"
                      "q_d1_rad,q_d2_rad,q_d3_rad,q_d4_rad,q_d5_rad,q_d6_rad,base_x_m,"),
            std::string::npos)
      << text;
  EXPECT_EQ(text.find("q7_rad"), std::string::npos) << text;
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << text;
  std::filesystem::remove(path);
}

TEST(TraceWriterTest, AnUnwritablePathIsAnErrorNamingIt) {
  try {
    TraceWriter writer("/nonexistent/folder/trace.csv", 2);
    FAIL() << "expected a std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "cannot write the trace file '/nonexistent/folder/trace.csv'");
  }
}

}  // namespace
}  // namespace ajar::sim
