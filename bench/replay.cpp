#include "replay.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <system_error>

#include "ajar/config/world_file.h"
#include "ajar/geometry/base_zone.h"
#include "ajar/geometry/collision_world.h"
#include "ajar/geometry/kinematic_chain.h"
#include "ajar/geometry/platform.h"
#include "ajar/robot/robot_model.h"
#include "ajar/robot/start_grasp.h"
#include "ajar/scenario/random_mechanism.h"
#include "ajar/sim/world_model.h"
#include "cli_conventions.h"

namespace ajar::bench {
namespace {

using Json = nlohmann::json;

// Display precision of the JSON (the viewer draws at screen resolution; these keep a 20 s
// episode's file small): decimals after the point.
constexpr int kLengthDecimals = 3;      // m: 1 mm
constexpr int kQuaternionDecimals = 4;  // 1e-4: about 0.2 mrad, 0.1 mm at 1 m
constexpr int kForceDecimals = 1;       // N
constexpr int kTimeDecimals = 3;        // s: the trace's 1 ms step
constexpr int kOpeningDecimals = 4;     // rad or m
constexpr int kDirectionDecimals = 3;   // unit vectors
// Points on the true constraint path of a mechanism that turns (a line needs two).
constexpr int kArcPoints = 97;
constexpr double kTwoPi = 2 * M_PI;

// `x` rounded to `decimals` places, as the double nearest that decimal (so the JSON prints it
// short: round(x 10^d) / 10^d is the double nearest the decimal, which prints as the decimal);
// -0 becomes 0 so that equal values print alike. Non-finite stays (the JSON writes null).
double Rounded(double x, int decimals) {
  if (!std::isfinite(x)) return x;
  const double scale = std::pow(10.0, decimals);
  return std::round(x * scale) / scale + 0.0;
}

void Append(Json* array, const Eigen::Vector3d& v, int decimals) {
  for (int i = 0; i < 3; ++i) array->push_back(Rounded(v[i], decimals));
}

// A rotation as a unit quaternion [x, y, z, w] with w >= 0 (q and -q are the same rotation; one
// sign keeps the output deterministic and the viewer's interpolation-free frames unambiguous).
void AppendRotation(Json* array, const Eigen::Matrix3d& R) {
  Eigen::Quaterniond q(R);
  q.normalize();
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  for (double c : {q.x(), q.y(), q.z(), q.w()}) array->push_back(Rounded(c, kQuaternionDecimals));
}

void AppendPose(Json* array, const Eigen::Isometry3d& X) {
  Append(array, X.translation(), kLengthDecimals);
  AppendRotation(array, X.linear());
}

// One shape at pose X (of its frame S in whatever frame the list is in): kind, size, p, q.
Json ShapeJson(const geometry::CollisionShape& shape, const Eigen::Isometry3d& X) {
  Json out;
  using Kind = geometry::CollisionShape::Kind;
  switch (shape.kind) {
    case Kind::kBox:
      out["kind"] = "box";
      out["size"] = Json::array();
      Append(&out["size"], shape.box_size_m, kLengthDecimals);
      break;
    case Kind::kCylinder:
      out["kind"] = "cylinder";
      out["radius"] = Rounded(shape.radius_m, kLengthDecimals);
      out["length"] = Rounded(shape.length_m, kLengthDecimals);
      break;
    case Kind::kSphere:
      out["kind"] = "sphere";
      out["radius"] = Rounded(shape.radius_m, kLengthDecimals);
      break;
  }
  out["p"] = Json::array();
  Append(&out["p"], X.translation(), kLengthDecimals);
  out["q"] = Json::array();
  AppendRotation(&out["q"], X.linear());
  return out;
}

bool ParseDouble(const std::string& text, double* value) {
  if (text.empty()) {
    *value = std::nan("");
    return true;
  }
  errno = 0;
  char* end = nullptr;
  *value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && errno != ERANGE;
}

std::string Trimmed(const std::string& s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  const auto last = s.find_last_not_of(" \t");
  return s.substr(first, last - first + 1);
}

// The platform frame P from a trace row's planar pose (z = 0, a turn about z: MobileBaseSpec).
Eigen::Isometry3d PlatformPose(double x_m, double y_m, double yaw_rad) {
  Eigen::Isometry3d X_WP = Eigen::Isometry3d::Identity();
  X_WP.translation() = Eigen::Vector3d(x_m, y_m, 0);
  X_WP.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return X_WP;
}

// The rows the frames show: for frame k at t_0 + k / rate, the last row at or before it; the
// last row closes the list if the last frame time falls before it.
std::vector<std::size_t> FrameRows(const Trace& trace, int time_column, double rate_hz) {
  std::vector<std::size_t> rows;
  const auto time = [&](std::size_t r) { return trace.rows[r][time_column]; };
  const double t0 = time(0);
  const double t_end = time(trace.rows.size() - 1);
  // Frame times are computed as t0 + k / rate (not accumulated) so that no drift creeps in; a
  // tolerance of 1 us keeps a row exactly on a frame time (1 ms steps at 50 Hz) on it.
  constexpr double kTolerance_s = 1e-6;
  std::size_t r = 0;
  for (long k = 0;; ++k) {
    const double t = t0 + static_cast<double>(k) / rate_hz;
    if (t > t_end + kTolerance_s) break;
    while (r + 1 < trace.rows.size() && time(r + 1) <= t + kTolerance_s) ++r;
    rows.push_back(r);
  }
  if (rows.back() != trace.rows.size() - 1) rows.push_back(trace.rows.size() - 1);
  return rows;
}

}  // namespace

int Trace::Column(const std::string& name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  if (it == columns.end())
    throw ReplayError("not a trace of `ajar run --trace` (ajar/sim/trace_writer.h): it lacks the column " +
                      name);
  return static_cast<int>(it - columns.begin());
}

const std::string& Trace::Meta(const std::string& key) const {
  const auto it = meta.find(key);
  if (it == meta.end())
    throw ReplayError("it lacks the '# " + key +
                      ": ...' line (a trace of `ajar run --trace`, ajar/sim/trace_writer.h, has one)");
  return it->second;
}

Trace ReadTrace(std::istream& in, const std::string& source_name) {
  Trace trace;
  std::string line;
  int line_number = 0;
  std::vector<std::string> fields;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (line.front() == '#') {
      const auto colon = line.find(':');
      if (colon == std::string::npos) continue;  // a comment, not metadata
      trace.meta[Trimmed(line.substr(1, colon - 1))] = Trimmed(line.substr(colon + 1));
      continue;
    }
    fields.clear();
    std::stringstream split(line);
    std::string field;
    while (std::getline(split, field, ',')) fields.push_back(field);
    if (!line.empty() && line.back() == ',') fields.emplace_back();
    if (trace.columns.empty()) {
      trace.columns = fields;
      continue;
    }
    // TraceWriter ends every row with a newline: a last line without one is what a run killed
    // mid-write leaves (its last number may be cut short too). The trace up to it is still the
    // episode's, so the line is dropped (and said), not an error.
    if (in.eof()) {
      trace.dropped_torn_last_row = true;
      break;
    }
    if (fields.size() != trace.columns.size())
      throw ReplayError(source_name + ": line " + std::to_string(line_number) + ": expected " +
                        std::to_string(trace.columns.size()) + " fields (the header row's), got " +
                        std::to_string(fields.size()));
    std::vector<double> row(fields.size());
    for (std::size_t i = 0; i < fields.size(); ++i) {
      if (!ParseDouble(fields[i], &row[i]))
        throw ReplayError(source_name + ": line " + std::to_string(line_number) + ": field " +
                          std::to_string(i + 1) + " ('" + trace.columns[i] +
                          "'): expected a number, got '" + fields[i] + "'");
    }
    trace.rows.push_back(std::move(row));
  }
  if (trace.columns.empty())
    throw ReplayError(source_name + ": has no header row: not a trace of `ajar run --trace`");
  if (trace.rows.empty())
    throw ReplayError(source_name + ": has no rows (the episode took no step)");
  return trace;
}

ReplayWorld LoadReplayWorld(const Trace& trace) {
  ReplayWorld out;
  const std::string& world_path = trace.Meta("world");
  const auto params = trace.meta.find("params");
  // A trace written before the '# params' line: the world's own parameter file.
  out.world = config::LoadWorldFile(world_path, params == trace.meta.end() ? "" : params->second);
  const std::string& mechanism = trace.Meta("mechanism");
  if (const auto seed_text = trace.meta.find("random_mechanism_seed"); seed_text != trace.meta.end()) {
    const std::optional<std::uint64_t> seed = scenario::ParseSeed(seed_text->second);
    if (!seed)
      throw ReplayError("'# random_mechanism_seed': expected a seed of decimal digits, got '" +
                        seed_text->second + "'");
    // A trace of `ajar run --random-ranges FILE` names its ranges file; others drew from the shipped.
    const auto ranges = trace.meta.find("random_ranges");
    const scenario::RandomMechanism drawn = scenario::DrawRandomMechanism(
        *seed,
        ranges == trace.meta.end() ? scenario::ShippedRandomMechanismRanges()
                                   : scenario::LoadRandomMechanismRanges(ranges->second),
        out.world);
    out.world = scenario::RandomMechanismWorld(out.world, drawn);
  }
  const std::optional<int> index = out.world.FindMechanism(mechanism);
  if (!index) throw ReplayError(NoSuchMechanism(world_path, mechanism) + ", but the trace is of it");
  out.mechanism_index = *index;
  const bool world_has_base = out.world.robot.mobile_base.has_value();
  if (trace.Meta("has_base") != (world_has_base ? "1" : "0"))
    throw ReplayError("'# has_base: " + trace.Meta("has_base") + "', but the robot of " +
                      world_path + (world_has_base ? " has a mobile base" : " has none"));
  return out;
}

Json BuildReplayData(const Trace& trace, const ReplayWorld& replay_world,
                     const ReplayOptions& options) {
  if (!(options.rate_hz > 0 && options.rate_hz <= 1000))
    throw ReplayError("the display rate must be in (0, 1000] Hz, got " +
                      Formatted("%g", options.rate_hz));
  const config::WorldSpec& world = replay_world.world;
  const config::MechanismSpec& mechanism = world.mechanisms.at(replay_world.mechanism_index);
  const robot::RobotSpec robot = world.RobotForTask(replay_world.mechanism_index);
  const geometry::KinematicChain chain = robot::LoadRobotChain(world.robot);
  const int n = chain.num_joints();

  // The columns, looked up once; a missing one is a ReplayError naming it.
  const int c_time = trace.Column("time_s");
  const int c_opening = trace.Column("opening");
  const auto vector_columns = [&](const std::string& name) {
    return std::array<int, 3>{trace.Column(name + "_x"), trace.Column(name + "_y"),
                              trace.Column(name + "_z")};
  };
  const std::array<int, 3> c_p_WH = vector_columns("p_WH_m");
  const std::array<int, 3> c_f_WH = vector_columns("f_WH_N");
  const std::array<int, 3> c_d_hat = vector_columns("d_hat_W");
  const int c_valid = trace.Column("estimate_valid");
  const int c_base_x = trace.Column("base_x_m");
  const int c_base_y = trace.Column("base_y_m");
  const int c_base_yaw = trace.Column("base_yaw_rad");
  std::vector<int> c_q(n);
  for (int i = 0; i < n; ++i) c_q[i] = trace.Column("q" + std::to_string(i) + "_rad");
  if (std::find(trace.columns.begin(), trace.columns.end(), "q" + std::to_string(n) + "_rad") !=
      trace.columns.end())
    throw ReplayError("the trace has more joint columns than the " + std::to_string(n) +
                      " joints of the robot of " + world.path);

  Json data;
  data["version"] = 1;
  Json& meta = data["meta"];
  meta["world"] = world.path;
  meta["mechanism"] = mechanism.name;
  for (const char* key : {"controller", "opening_unit"}) meta[key] = trace.Meta(key);
  meta["has_base"] = robot.mobile_base.has_value();
  meta["target"] = mechanism.target;
  double force_limit_N = 0;
  if (!ParseDouble(trace.Meta("force_limit_N"), &force_limit_N) || !(force_limit_N > 0))
    throw ReplayError("'# force_limit_N': expected a positive number, got '" +
                      trace.Meta("force_limit_N") + "'");
  meta["force_limit_N"] = force_limit_N;
  // The footer: absent from a trace cut short (a killed run) or written before it existed.
  const auto success = trace.meta.find("success");
  meta["success"] = success == trace.meta.end() ? Json(nullptr) : Json(success->second == "1");
  const auto reason = trace.meta.find("reason");
  meta["reason"] = reason == trace.meta.end() ? "(not in the trace)" : reason->second;
  meta["time_s"] = Rounded(trace.rows.back()[c_time], kTimeDecimals);
  meta["rate_hz"] = options.rate_hz;
  meta["trace_rows"] = trace.rows.size();

  // The static scene: furniture and every other mechanism closed, as the robot's collision model
  // has them (one source of where the world's shapes are).
  const geometry::CollisionWorld scene = sim::BuildCollisionWorld(world);
  const std::string moving_object = "mechanism/" + mechanism.name;
  Json statics = Json::array();
  for (int o = 0; o < scene.num_objects(); ++o) {
    const std::string& name = scene.object_name(o);
    if (name == moving_object) continue;
    Json object;
    object["name"] = name;
    object["kind"] = name.rfind("mechanism/", 0) == 0 ? "mechanism" : "furniture";
    object["shapes"] = Json::array();
    for (int s = 0; s < scene.num_shapes(); ++s) {
      const geometry::WorldShape& shape = scene.shape(s);
      if (shape.object_index == o) object["shapes"].push_back(ShapeJson(shape.shape, shape.X_WS));
    }
    statics.push_back(std::move(object));
  }
  data["static"] = std::move(statics);

  // The bodies that move: the links with shapes (their shapes in L), the platform (in P), the
  // mechanism's moving body (in M).
  Json bodies = Json::array();
  std::vector<int> shown_links;
  for (int l = 0; l <= n; ++l) {
    const geometry::ChainLink& link = chain.links()[l];
    if (link.collisions.empty()) continue;
    Json body;
    body["name"] = link.name;
    body["kind"] = "link";
    body["shapes"] = Json::array();
    for (const geometry::CollisionShape& shape : link.collisions)
      body["shapes"].push_back(ShapeJson(shape, shape.X_LS));
    bodies.push_back(std::move(body));
    shown_links.push_back(l);
  }
  std::optional<geometry::PlatformModel> platform;
  data["zone"] = nullptr;
  if (robot.mobile_base) {
    platform = robot::LoadRobotPlatform(world.robot);
    Json body;
    body["name"] = platform->name;
    body["kind"] = "platform";
    body["shapes"] = Json::array();
    for (const geometry::CollisionShape& shape : platform->shapes)
      body["shapes"].push_back(ShapeJson(shape, shape.X_LS));
    if (!world.params.mobile)
      throw ReplayError("the robot of " + world.path + " has a base but " + world.params_path +
                        " has no 'mobile:' section");
    const geometry::BaseZone zone(chain, *platform, world.params.mobile->zone);
    data["zone"]["body"] = bodies.size();
    data["zone"]["shape"] = ShapeJson(zone.zone_P(), zone.zone_P().X_LS);
    bodies.push_back(std::move(body));
  }
  {
    Json body;
    body["name"] = moving_object;
    body["kind"] = "mechanism";
    body["shapes"] = Json::array();
    for (const geometry::CollisionShape& shape : mechanism.shapes)
      body["shapes"].push_back(ShapeJson(shape, shape.X_LS));
    if (mechanism.handle_shape)
      body["shapes"].push_back(ShapeJson(*mechanism.handle_shape, mechanism.handle_shape->X_LS));
    bodies.push_back(std::move(body));
  }
  data["bodies"] = std::move(bodies);

  // The true constraint: where the handle goes over the joint's range (a crank: one turn).
  Json constraint = Json::array();
  {
    const double from = std::isfinite(mechanism.lower) ? mechanism.lower : 0.0;
    const double to = std::isfinite(mechanism.upper) ? mechanism.upper : std::max(kTwoPi, mechanism.target);
    const int points = mechanism.rotates() ? kArcPoints : 2;
    for (int k = 0; k < points; ++k) {
      const double opening = from + (to - from) * k / (points - 1);
      Append(&constraint, mechanism.OpeningMotion_W(opening) * mechanism.p_WH, kLengthDecimals);
    }
  }
  data["constraint_W"] = std::move(constraint);
  data["handle_closed_W"] = Json::array();
  Append(&data["handle_closed_W"], mechanism.p_WH, kLengthDecimals);

  // The frames.
  const std::vector<std::size_t> frame_rows = FrameRows(trace, c_time, options.rate_hz);
  Json t = Json::array(), opening = Json::array(), p_WH = Json::array(), f_WH = Json::array(),
       d_hat = Json::array(), valid = Json::array(), X_WB = Json::array();
  geometry::KinematicsData kinematics(chain);
  controller::VectorJ q(n);
  const auto row_vector = [](const std::vector<double>& row, const std::array<int, 3>& c) {
    return Eigen::Vector3d(row[c[0]], row[c[1]], row[c[2]]);
  };
  for (const std::size_t r : frame_rows) {
    const std::vector<double>& row = trace.rows[r];
    t.push_back(Rounded(row[c_time], kTimeDecimals));
    opening.push_back(Rounded(row[c_opening], kOpeningDecimals));
    Append(&p_WH, row_vector(row, c_p_WH), kLengthDecimals);
    Append(&f_WH, row_vector(row, c_f_WH), kForceDecimals);
    Append(&d_hat, row_vector(row, c_d_hat), kDirectionDecimals);
    valid.push_back(row[c_valid] != 0 ? 1 : 0);
    for (int i = 0; i < n; ++i) q[i] = row[c_q[i]];
    if (!q.allFinite())
      throw ReplayError("a row at t = " + Formatted("%.3f", row[c_time]) +
                        " s has a joint angle that is not a finite number");
    Eigen::Isometry3d X_WA = robot.X_WB;  // the arm's base
    Eigen::Isometry3d X_WP = Eigen::Isometry3d::Identity();
    if (platform) {
      X_WP = PlatformPose(row[c_base_x], row[c_base_y], row[c_base_yaw]);
      X_WA = X_WP * platform->X_PA;
    }
    geometry::ForwardKinematics(chain, X_WA, q, &kinematics);
    for (const int l : shown_links) AppendPose(&X_WB, kinematics.X_WL[l]);
    if (platform) AppendPose(&X_WB, X_WP);
    AppendPose(&X_WB, mechanism.X_WM_at(row[c_opening]));
  }
  Json& frames = data["frames"];
  frames["count"] = frame_rows.size();
  frames["t"] = std::move(t);
  frames["opening"] = std::move(opening);
  frames["p_WH"] = std::move(p_WH);
  frames["f_WH"] = std::move(f_WH);
  frames["d_hat_W"] = std::move(d_hat);
  frames["estimate_valid"] = std::move(valid);
  frames["X_WB"] = std::move(X_WB);
  return data;
}

std::string ReplayHtml(const Json& data, const std::string& viewer_js) {
  if (viewer_js.find("</script") != std::string::npos)
    throw ReplayError("the viewer bundle contains '</script', which would end its script element");
  // Inside <script type="application/json"> the only thing to keep out is "</script": JSON never
  // needs a raw '<' (strings may carry one), so every '<' is written as \u003c.
  const std::string json_text = data.dump();
  std::string escaped;
  escaped.reserve(json_text.size());
  for (char c : json_text) {
    if (c == '<') escaped += "\\u003c";
    else escaped += c;
  }
  std::string title = data.at("meta").at("mechanism").get<std::string>();
  std::string title_html;
  for (char c : title) {
    switch (c) {
      case '<': title_html += "&lt;"; break;
      case '>': title_html += "&gt;"; break;
      case '&': title_html += "&amp;"; break;
      default: title_html += c;
    }
  }
  std::string html;
  html.reserve(escaped.size() + viewer_js.size() + 1024);
  html += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  html += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  html += "<title>ajar replay: " + title_html + "</title>\n";
  html += "<style>html,body{margin:0;height:100%;overflow:hidden;background:#f4f4f2;"
          "font:13px/1.4 system-ui,sans-serif}</style>\n</head>\n<body>\n";
  html += "<script type=\"application/json\" id=\"ajar-replay-data\">";
  html += escaped;
  html += "</script>\n<script>\n";
  html += viewer_js;
  html += "\n</script>\n</body>\n</html>\n";
  return html;
}

std::string ReplayViewerPath() { return AJAR_REPLAY_VIEWER_JS; }

ReplayCommand::ReplayCommand(CLI::App* app) {
  replay_ = app->add_subcommand(
      "replay",
      "A 3D replay of one episode from `ajar run --trace FILE.csv`, as one self-contained HTML "
      "file to open in a browser (bench/replay.h)");
  replay_->add_option("trace", trace_path_, "The trace (CSV) written by `ajar run --trace`")
      ->required()
      ->check(CLI::ExistingFile);
  replay_->add_option("--out", out_path_, "The HTML file to write")->required();
  replay_->add_option("--rate", rate_hz_, "Display frames per simulated second, (0, 1000]")
      ->capture_default_str();
}

int ReplayCommand::Run() const {
  if (!(rate_hz_ > 0 && rate_hz_ <= 1000)) {
    std::cerr << "ajar replay: --rate: expected a rate in (0, 1000] Hz, got " << rate_hz_ << "\n";
    return kExitUsage;
  }
  const std::string viewer_path = ReplayViewerPath();
  std::ifstream viewer_in(viewer_path, std::ios::binary);
  if (!viewer_in) {
    std::cerr << "ajar replay: the viewer bundle " << viewer_path
              << " is missing: build it with `cmake --build build --target ajar_replay_viewer` "
                 "(it needs node and npm: scripts/install-deps.sh, then configure again)\n";
    return kExitInputError;
  }
  const std::string viewer_js((std::istreambuf_iterator<char>(viewer_in)),
                              std::istreambuf_iterator<char>());
  std::ifstream in(trace_path_);
  if (!in) {
    std::cerr << "ajar replay: " << trace_path_ << ": cannot be read\n";
    return kExitInputError;
  }
  std::string html;
  try {
    const Trace trace = ReadTrace(in, trace_path_);
    const ReplayWorld world = LoadReplayWorld(trace);
    ReplayOptions options;
    options.rate_hz = rate_hz_;
    html = ReplayHtml(BuildReplayData(trace, world, options), viewer_js);
    if (trace.dropped_torn_last_row)
      std::cerr << "ajar replay: " << trace_path_
                << ": its last line is cut short (a run killed while writing it?): replayed without it\n";
  } catch (const ReplayError& e) {
    const std::string what = e.what();
    // ReadTrace names the file itself; the checks after it do not.
    std::cerr << "ajar replay: " << (what.rfind(trace_path_, 0) == 0 ? "" : trace_path_ + ": ")
              << what << "\n";
    return kExitInputError;
  }
  std::ofstream out(out_path_, std::ios::binary);
  out << html;
  out.close();
  if (!out) {
    std::cerr << "ajar replay: --out: cannot write '" << out_path_ << "'\n";
    return kExitInputError;
  }
  std::printf("wrote %s (%.1f MB)\n", out_path_.c_str(), static_cast<double>(html.size()) / 1e6);
  return 0;
}

}  // namespace ajar::bench
