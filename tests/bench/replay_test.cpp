// `ajar replay`'s parts (bench/replay.h): the trace reader, the frames it samples, the poses it
// computes, the HTML's size and determinism. Traces are written here by the real TraceWriter
// from made-up motions (no episode runs); the end-to-end test in a browser is tests/replay/.
#include "replay.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>

#include "ajar/config/world_file.h"
#include "ajar/geometry/kinematic_chain.h"
#include "ajar/robot/robot_model.h"
#include "ajar/robot/start_grasp.h"
#include "ajar/sim/trace_writer.h"

namespace ajar::bench {

using sim::TraceWriter;

namespace {

std::string SourcePath(const std::string& relative) { return std::string(AJAR_SOURCE_DIR) + "/" + relative; }

std::filesystem::path ScratchDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("ajar_replay_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// A made-up episode on mechanism `mechanism` of `world_path`: `duration_s` at 1 kHz, the opening
// growing linearly to the target, every joint swinging by 0.2 rad around the seed posture, a
// mobile platform driving along +x at 0.05 m/s and turning at 0.1 rad/s. Written by TraceWriter,
// as `ajar run --trace` writes it, with the footer.
std::string WriteTrace(const std::filesystem::path& path, const std::string& world_path,
                       const std::string& mechanism, double duration_s) {
  const config::WorldSpec world = config::LoadWorldFile(world_path);
  const int index = *world.FindMechanism(mechanism);
  const config::MechanismSpec& m = world.mechanisms[index];
  const geometry::KinematicChain chain = robot::LoadRobotChain(world.robot);
  const int n = chain.num_joints();
  TraceWriter writer(path.string(), n);
  writer.Describe(world, index, sim::EpisodeOptions{});
  robot::RobotState state;
  state.q = controller::VectorJ::Zero(n);
  robot::ControllerTelemetry telemetry;
  telemetry.q_d = controller::VectorJ::Zero(n);
  sim::StepSample sample;
  sample.state = &state;
  sample.telemetry = &telemetry;
  const int steps = static_cast<int>(std::lround(duration_s / world.time_step_s));
  for (int k = 1; k <= steps; ++k) {
    const double t = k * world.time_step_s;
    sample.time_s = t;
    sample.opening = m.target * t / duration_s;
    sample.p_WH = m.OpeningMotion_W(sample.opening) * m.p_WH;
    sample.f_WH = Eigen::Vector3d(10 * std::sin(t), 5, -2);
    sample.tangent_W = Eigen::Vector3d::UnitX();
    telemetry.d_hat_W = Eigen::Vector3d(std::cos(t), std::sin(t), 0);
    telemetry.estimate_valid = k % 2 == 0;
    for (int i = 0; i < n; ++i) state.q[i] = world.robot.seed_posture_rad[i] + 0.2 * std::sin(t + i);
    telemetry.q_d = state.q;
    sample.X_WP = Eigen::Isometry3d::Identity();
    if (world.robot.mobile_base) {
      sample.X_WP = world.RobotForTask(index).mobile_base->X_WP;
      sample.X_WP.translation().x() += 0.05 * t;
      sample.X_WP.linear() =
          Eigen::AngleAxisd(0.1 * t, Eigen::Vector3d::UnitZ()).toRotationMatrix() * sample.X_WP.linear();
    }
    writer.Write(sample);
  }
  sim::EpisodeResult result;
  result.success = false;
  result.reason = "time-limit";
  result.time_s = duration_s;
  writer.Finish(result);
  return path.string();
}

Trace Read(const std::string& path) {
  std::ifstream in(path);
  return ReadTrace(in, path);
}

std::string ViewerJs() {
  std::ifstream in(ReplayViewerPath(), std::ios::binary);
  if (!in) return "";
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// Pose number k (7 values: p then q) of the flat X_WB array.
Eigen::Isometry3d PoseAt(const nlohmann::json& flat, std::size_t k) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(flat[7 * k], flat[7 * k + 1], flat[7 * k + 2]);
  const Eigen::Quaterniond q(flat[7 * k + 6].get<double>(), flat[7 * k + 3].get<double>(),
                             flat[7 * k + 4].get<double>(), flat[7 * k + 5].get<double>());
  X.linear() = q.normalized().toRotationMatrix();
  return X;
}

TEST(ReadTraceTest, ReadsMetadataBeforeAndAfterTheRowsAndEmptyFieldsAsNan) {
  std::istringstream in(
      "# world: w.yaml\n# mechanism: door\ntime_s,opening,x\n0.001,0.5,\n0.002,0.25,3\n"
      "# reason: blocked\n# success: 0\n");
  const Trace trace = ReadTrace(in, "t.csv");
  EXPECT_EQ(trace.Meta("world"), "w.yaml");
  EXPECT_EQ(trace.Meta("reason"), "blocked");
  EXPECT_EQ(trace.Meta("success"), "0");
  EXPECT_EQ(trace.columns, (std::vector<std::string>{"time_s", "opening", "x"}));
  ASSERT_EQ(trace.rows.size(), 2u);
  EXPECT_TRUE(std::isnan(trace.rows[0][2]));
  EXPECT_EQ(trace.rows[1][2], 3.0);
  EXPECT_EQ(trace.Column("opening"), 1);
  EXPECT_THROW(trace.Column("q0_rad"), ReplayError);
  EXPECT_THROW(trace.Meta("controller"), ReplayError);
}

TEST(ReadTraceTest, NamesTheLineAndTheFieldOfABadRow) {
  const auto error = [](const std::string& text) {
    std::istringstream in(text);
    try {
      ReadTrace(in, "t.csv");
    } catch (const ReplayError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error("# a: b\ntime_s,opening\n0.001,x\n"),
            "t.csv: line 3: field 2 ('opening'): expected a number, got 'x'");
  EXPECT_EQ(error("time_s,opening\n0.001,1,2\n"), "t.csv: line 2: expected 2 fields (the header row's), got 3");
  EXPECT_EQ(error("# a: b\n"), "t.csv: has no header row: not a trace of `ajar run --trace`");
  // A torn last row (no newline: 0.25 cut to 0.2, say) of a killed run is left out.
  std::istringstream torn("time_s,opening\n0.001,0.5\n0.002,0.2");
  const Trace trace = ReadTrace(torn, "t.csv");
  EXPECT_TRUE(trace.dropped_torn_last_row);
  EXPECT_EQ(trace.rows.size(), 1u);
  std::istringstream whole("time_s,opening\n0.001,0.5\n0.002,0.25\n");
  EXPECT_FALSE(ReadTrace(whole, "t.csv").dropped_torn_last_row);
  EXPECT_EQ(error("time_s,opening\n0.001,0.5\n0.002\n0.003,1\n"),
            "t.csv: line 3: expected 2 fields (the header row's), got 1");
  EXPECT_EQ(error("time_s,opening\n"), "t.csv: has no rows (the episode took no step)");
}

// A 20 s episode at 1 kHz (20000 rows) of the kitchen's door: 60 Hz frames, each the last row at
// or before k / 60 s after the first row, the door at the row's opening, the HTML under 5 MB.
TEST(ReplayTest, TwentySecondsOfTheKitchenDoorAt60HzFitInFiveMegabytes) {
  const std::filesystem::path dir = ScratchDir("twenty_seconds");
  const std::string path = WriteTrace(dir / "door.csv", SourcePath("worlds/kitchen.yaml"), "cupboard_left", 20.0);
  const Trace trace = Read(path);
  ASSERT_EQ(trace.rows.size(), 20000u);
  const ReplayWorld world = LoadReplayWorld(trace);
  const nlohmann::json data = BuildReplayData(trace, world, ReplayOptions{});
  const nlohmann::json& frames = data.at("frames");
  // t0 = 0.001 s; frames at 0.001 + k / 60 up to 19.990 (k = 1199), then the last row, 20.000.
  ASSERT_EQ(frames.at("count"), 1201);
  EXPECT_EQ(frames.at("t")[0], 0.001);
  EXPECT_EQ(frames.at("t")[1], 0.017);   // 0.0177 -> the row at 0.017
  EXPECT_EQ(frames.at("t")[3], 0.051);   // exactly 0.051: on a row
  EXPECT_EQ(frames.at("t")[1199], 19.984);  // 0.001 + 1199 / 60 = 19.9843
  EXPECT_EQ(frames.at("t")[1200], 20.0);
  EXPECT_EQ(data.at("meta").at("reason"), "time-limit");
  EXPECT_EQ(data.at("meta").at("success"), false);
  EXPECT_EQ(data.at("meta").at("trace_rows"), 20000);

  // The bodies: the LWR's links with shapes, then the door (no platform).
  const nlohmann::json& bodies = data.at("bodies");
  ASSERT_GE(bodies.size(), 2u);
  EXPECT_EQ(bodies.back().at("kind"), "mechanism");
  EXPECT_EQ(bodies.back().at("name"), "mechanism/cupboard_left");
  EXPECT_TRUE(data.at("zone").is_null());
  const std::size_t num_bodies = bodies.size();
  ASSERT_EQ(frames.at("X_WB").size(), 7 * num_bodies * 1201);
  // The door's pose at frame 600 (t = 10.001 s, opening 10.001 / 20 of the target), to the JSON's
  // 1 mm and 1e-4.
  const config::MechanismSpec& door = world.world.mechanisms[world.mechanism_index];
  const double opening = door.target * 10.001 / 20.0;
  EXPECT_NEAR(frames.at("opening")[600].get<double>(), opening, 5e-5);
  const Eigen::Isometry3d X_WM = PoseAt(frames.at("X_WB"), 600 * num_bodies + num_bodies - 1);
  const Eigen::Isometry3d expected = door.X_WM_at(opening);
  EXPECT_LT((X_WM.translation() - expected.translation()).norm(), 1e-3);
  EXPECT_LT(Eigen::AngleAxisd(X_WM.linear().transpose() * expected.linear()).angle(), 5e-4);
  // The handle point carried over; the constraint's arc from closed (0 deg) to upper (120 deg).
  EXPECT_NEAR(frames.at("p_WH")[3 * 600].get<double>(), (door.OpeningMotion_W(opening) * door.p_WH).x(), 6e-4);
  const nlohmann::json& arc = data.at("constraint_W");
  EXPECT_EQ(arc.size(), 3u * 97u);
  EXPECT_NEAR(arc[0].get<double>(), door.p_WH.x(), 5e-4);
  EXPECT_NEAR(arc[arc.size() - 3].get<double>(), (door.OpeningMotion_W(door.upper) * door.p_WH).x(), 5e-4);
  // Furniture and the other mechanisms, closed; not the door itself.
  for (const nlohmann::json& object : data.at("static"))
    EXPECT_NE(object.at("name"), "mechanism/cupboard_left");

  const std::string viewer = ViewerJs();
  if (viewer.empty()) GTEST_SKIP() << "the viewer bundle " << ReplayViewerPath() << " was not built";
  const std::string html = ReplayHtml(data, viewer);
  std::cout << "20 s LWR episode at 1 kHz: replay " << html.size() << " bytes (" << data.dump().size()
            << " of data, " << viewer.size() << " of viewer)\n";
  RecordProperty("html_bytes", std::to_string(html.size()));
  EXPECT_LT(html.size(), 5000000u);
  // The same trace, the same file.
  EXPECT_EQ(ReplayHtml(BuildReplayData(Read(path), LoadReplayWorld(Read(path)), ReplayOptions{}), viewer), html);
  std::filesystem::remove_all(dir);
}

// The Panda's links are mesh hulls: each is drawn as its hull's vertices and triangles, to 1 mm.
TEST(ReplayTest, MeshHullsCarryTheirVerticesAndTriangles) {
  const std::filesystem::path dir = ScratchDir("panda");
  const std::string path =
      WriteTrace(dir / "panda.csv", SourcePath("worlds/kitchen_panda.yaml"), "sash", 0.1);
  const Trace trace = Read(path);
  const ReplayWorld world = LoadReplayWorld(trace);
  const nlohmann::json data = BuildReplayData(trace, world, ReplayOptions{});
  const geometry::KinematicChain chain = robot::LoadRobotChain(world.world.robot);
  const geometry::CollisionShape& hand = chain.links()[7].collisions[1];  // the hand's body
  ASSERT_EQ(hand.kind, geometry::CollisionShape::Kind::kConvex);
  int convex = 0;
  bool found_hand = false;
  for (const nlohmann::json& body : data.at("bodies"))
    for (const nlohmann::json& shape : body.at("shapes")) {
      if (shape.at("kind") != "convex") continue;
      ++convex;
      const std::size_t n = shape.at("vertices").size() / 3;
      EXPECT_EQ(shape.at("vertices").size() % 3, 0u);
      EXPECT_EQ(shape.at("triangles").size() % 3, 0u);
      for (const nlohmann::json& i : shape.at("triangles")) EXPECT_LT(i.get<std::size_t>(), n);
      if (n != hand.hull->vertices.size() || shape.at("triangles").size() != 3 * hand.hull->triangles.size())
        continue;
      bool same = true;  // the fingers have 8 corners too: the hand is the one at its place
      for (std::size_t v = 0; v < n; ++v)
        for (int k = 0; k < 3; ++k)
          same = same && std::abs(shape.at("vertices")[3 * v + k].get<double>() - hand.hull->vertices[v][k]) <= 5e-4;
      found_hand = found_hand || same;
    }
  EXPECT_EQ(convex, 11);  // links 0-7, the hand and its two fingers
  EXPECT_TRUE(found_hand);
  std::filesystem::remove_all(dir);
}

// The mobile manipulator: the platform is a body posed by the trace's base columns, the arm's
// base on it at X_PA, the critical zone attached to it.
TEST(ReplayTest, TheMobileRobotsPlatformCarriesTheArmAndTheZone) {
  const std::filesystem::path dir = ScratchDir("mobile");
  const std::string path = WriteTrace(dir / "mobile.csv", SourcePath("worlds/mobile.yaml"), "cupboard_door", 2.0);
  const Trace trace = Read(path);
  const ReplayWorld world = LoadReplayWorld(trace);
  ReplayOptions options;
  options.rate_hz = 10;
  const nlohmann::json data = BuildReplayData(trace, world, options);
  const nlohmann::json& bodies = data.at("bodies");
  const std::size_t platform = data.at("zone").at("body");
  ASSERT_LT(platform, bodies.size());
  EXPECT_EQ(bodies[platform].at("kind"), "platform");
  // The shipped box zone: one shape, the same in both fields.
  ASSERT_EQ(data.at("zone").at("shapes").size(), 1u);
  EXPECT_EQ(data.at("zone").at("shapes")[0], data.at("zone").at("shape"));
  EXPECT_EQ(data.at("zone").at("shape").at("kind"), "box");
  EXPECT_EQ(data.at("frames").at("count"), 21);  // 0.001 .. 1.901 s at 10 Hz, then 2.000
  // Frame 10 (t = 1.001 s): the platform 0.05 m/s x 1.001 s along +x of its start, turned 0.1001 rad.
  const Eigen::Isometry3d X_WP0 = world.world.RobotForTask(world.mechanism_index).mobile_base->X_WP;
  const Eigen::Isometry3d X_WP = PoseAt(data.at("frames").at("X_WB"), 10 * bodies.size() + platform);
  EXPECT_NEAR(X_WP.translation().x(), X_WP0.translation().x() + 0.05 * 1.001, 1e-3);
  EXPECT_NEAR(X_WP.translation().y(), X_WP0.translation().y(), 1e-3);
  const double yaw0 = std::atan2(X_WP0.linear()(1, 0), X_WP0.linear()(0, 0));
  EXPECT_NEAR(std::atan2(X_WP.linear()(1, 0), X_WP.linear()(0, 0)), yaw0 + 0.1001, 5e-4);
  // The arm's base link (the first body) sits at X_WP X_PA.
  const geometry::PlatformModel model = robot::LoadRobotPlatform(world.world.robot);
  const Eigen::Isometry3d X_WA = PoseAt(data.at("frames").at("X_WB"), 10 * bodies.size());
  EXPECT_LT((X_WA.translation() - (X_WP * model.X_PA).translation()).norm(), 2e-3);
  std::filesystem::remove_all(dir);
}

TEST(ReplayTest, SaysWhenTheTraceDoesNotFitTheWorld) {
  const std::filesystem::path dir = ScratchDir("mismatch");
  const std::string path = WriteTrace(dir / "door.csv", SourcePath("worlds/kitchen.yaml"), "cupboard_left", 0.01);
  Trace trace = Read(path);
  trace.meta["mechanism"] = "no_such_door";
  try {
    LoadReplayWorld(trace);
    ADD_FAILURE() << "no error";
  } catch (const ReplayError& e) {
    EXPECT_NE(std::string(e.what()).find("has no mechanism 'no_such_door'"), std::string::npos) << e.what();
  }
  trace.meta["mechanism"] = "cupboard_left";
  trace.meta["has_base"] = "1";
  EXPECT_THROW(LoadReplayWorld(trace), ReplayError);
  trace.meta["has_base"] = "0";
  ReplayOptions options;
  options.rate_hz = 0;
  EXPECT_THROW(BuildReplayData(trace, LoadReplayWorld(trace), options), ReplayError);
  // A robot with 7 joints, a trace with 6.
  Trace six = Read(path);
  const int q6 = six.Column("q6_rad");
  six.columns[q6] = "unused";
  EXPECT_THROW(BuildReplayData(six, LoadReplayWorld(six), ReplayOptions{}), ReplayError);
  std::filesystem::remove_all(dir);
}

// A drawn mechanism is drawn again from the trace's seed, and from its ranges file when it names one
// (`ajar run --random-ranges`): the shipped ranges make seed 12 a side door, drawers-only ranges a
// drawer.
TEST(ReplayTest, DrawsARandomMechanismAgainFromTheTracesRangesFile) {
  const std::filesystem::path dir = ScratchDir("random_ranges");
  std::ifstream in(SourcePath("worlds/random_mechanisms.yaml"));
  std::string ranges((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const char* kind : {"side_door", "flap_door", "sash", "crank"}) {
    const std::string field = std::string("weight_") + kind + ": ";
    const std::size_t at = ranges.find(field) + field.size();
    ranges.replace(at, ranges.find(' ', at) - at, "0");
  }
  std::ofstream(dir / "drawers.yaml") << ranges;
  Trace trace;
  trace.meta = {{"world", SourcePath("worlds/default.yaml")},
                {"params", SourcePath("worlds/params/default.yaml")},
                {"mechanism", "random_12"},
                {"random_mechanism_seed", "12"},
                {"has_base", "0"}};
  EXPECT_EQ(LoadReplayWorld(trace).world.mechanisms.at(0).type, config::MechanismSpec::Type::kRevolute);
  trace.meta["random_ranges"] = (dir / "drawers.yaml").string();
  EXPECT_EQ(LoadReplayWorld(trace).world.mechanisms.at(0).type, config::MechanismSpec::Type::kPrismatic);
  std::filesystem::remove_all(dir);
}

TEST(ReplayTest, TheJsonCannotEndItsScriptElement) {
  nlohmann::json data;
  data["meta"]["mechanism"] = "a</script><b>";
  const std::string html = ReplayHtml(data, "console.log(1);");
  EXPECT_EQ(html.find("</script><b>"), std::string::npos);
  EXPECT_NE(html.find("\\u003c/script>\\u003cb>"), std::string::npos);
  EXPECT_NE(html.find("<title>ajar replay: a&lt;/script&gt;&lt;b&gt;</title>"), std::string::npos);
  EXPECT_THROW(ReplayHtml(data, "x = '</script>';"), ReplayError);
}

}  // namespace
}  // namespace ajar::bench
