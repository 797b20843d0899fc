// `ajar replay`'s data: the JSON the viewer reads (replay.h, BuildReplayData).
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "ajar/geometry/base_zone.h"
#include "ajar/geometry/collision_world.h"
#include "ajar/geometry/kinematic_chain.h"
#include "ajar/geometry/platform.h"
#include "ajar/robot/robot_model.h"
#include "ajar/sim/world_model.h"
#include "cli_conventions.h"
#include "replay.h"
#include "replay_internal.h"

namespace ajar::bench {
namespace {

using Json = nlohmann::json;
using internal::ParseDouble;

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
      break;    case Kind::kConvex:
      // A mesh's convex hull, drawn as it collides: vertices (n x 3, flat, in S) and triangles
      // (f x 3, flat, counter-clockwise seen from outside).
      out["kind"] = "convex";
      out["vertices"] = Json::array();
      out["triangles"] = Json::array();
      if (shape.hull) {
        for (const Eigen::Vector3d& v : shape.hull->vertices)
          Append(&out["vertices"], v, kLengthDecimals);
        for (const std::array<int, 3>& t : shape.hull->triangles)
          for (const int i : t) out["triangles"].push_back(i);
      }
      break;
  }
  out["p"] = Json::array();
  Append(&out["p"], X.translation(), kLengthDecimals);
  out["q"] = Json::array();
  AppendRotation(&out["q"], X.linear());
  return out;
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


// The trace's columns the replay reads, looked up once; a missing one is a ReplayError naming it.
struct TraceColumns {
  TraceColumns(const Trace& trace, int num_joints, const std::string& world_path)
      : time(trace.Column("time_s")),
        opening(trace.Column("opening")),
        p_WH(Vector(trace, "p_WH_m")),
        f_WH(Vector(trace, "f_WH_N")),
        d_hat_W(Vector(trace, "d_hat_W")),
        estimate_valid(trace.Column("estimate_valid")),
        base_x(trace.Column("base_x_m")),
        base_y(trace.Column("base_y_m")),
        base_yaw(trace.Column("base_yaw_rad")) {
    for (int i = 0; i < num_joints; ++i)
      q.push_back(trace.Column("q" + std::to_string(i) + "_rad"));
    const std::string one_more = "q" + std::to_string(num_joints) + "_rad";
    if (std::find(trace.columns.begin(), trace.columns.end(), one_more) != trace.columns.end())
      throw ReplayError("the trace has more joint columns than the " + std::to_string(num_joints) +
                        " joints of the robot of " + world_path);
  }
  static std::array<int, 3> Vector(const Trace& trace, const std::string& name) {
    return {trace.Column(name + "_x"), trace.Column(name + "_y"), trace.Column(name + "_z")};
  }
  static Eigen::Vector3d At(const std::vector<double>& row, const std::array<int, 3>& c) {
    return Eigen::Vector3d(row[c[0]], row[c[1]], row[c[2]]);
  }

  int time, opening;
  std::array<int, 3> p_WH, f_WH, d_hat_W;
  int estimate_valid, base_x, base_y, base_yaw;
  std::vector<int> q;  // one per joint
};

Json MetaJson(const Trace& trace, const config::WorldSpec& world,
              const config::MechanismSpec& mechanism, bool has_base, const TraceColumns& columns,
              const ReplayOptions& options) {
  Json meta;
  meta["world"] = world.path;
  meta["mechanism"] = mechanism.name;
  for (const char* key : {"controller", "opening_unit"}) meta[key] = trace.Meta(key);
  meta["has_base"] = has_base;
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
  meta["time_s"] = Rounded(trace.rows.back()[columns.time], kTimeDecimals);
  meta["rate_hz"] = options.rate_hz;
  meta["trace_rows"] = trace.rows.size();
  return meta;
}

// The static scene: furniture and every other mechanism closed, as the robot's collision model
// has them (one source of where the world's shapes are).
Json StaticJson(const config::WorldSpec& world, const std::string& moving_object) {
  const geometry::CollisionWorld scene = sim::BuildCollisionWorld(world);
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
  return statics;
}

Json BodyJson(const std::string& name, const char* kind,
              const std::vector<geometry::CollisionShape>& shapes) {
  Json body;
  body["name"] = name;
  body["kind"] = kind;
  body["shapes"] = Json::array();
  for (const geometry::CollisionShape& shape : shapes)
    body["shapes"].push_back(ShapeJson(shape, shape.X_LS));
  return body;
}

// The bodies that move: the links with shapes (their shapes in L; *shown_links their indices),
// the platform (in P, and `data`'s zone on it), the mechanism's moving body (in M).
Json BodiesJson(const geometry::KinematicChain& chain, const geometry::PlatformModel* platform,
                const config::WorldSpec& world, const config::MechanismSpec& mechanism,
                std::vector<int>* shown_links, Json* data) {
  Json bodies = Json::array();
  for (int l = 0; l <= chain.num_joints(); ++l) {
    const geometry::ChainLink& link = chain.links()[l];
    if (link.collisions.empty()) continue;
    bodies.push_back(BodyJson(link.name, "link", link.collisions));
    shown_links->push_back(l);
  }
  (*data)["zone"] = nullptr;
  if (platform != nullptr) {
    if (!world.params.mobile)
      throw ReplayError("the robot of " + world.path + " has a base but " + world.params_path +
                        " has no 'mobile:' section");
    const geometry::BaseZone zone(chain, *platform, world.params.mobile->zone);
    (*data)["zone"]["body"] = bodies.size();
    (*data)["zone"]["shape"] = ShapeJson(zone.zone_P(), zone.zone_P().X_LS);
    (*data)["zone"]["shapes"] = Json::array();  // a capsule or platform zone has several
    for (const geometry::CollisionShape& shape : zone.zone_shapes_P())
      (*data)["zone"]["shapes"].push_back(ShapeJson(shape, shape.X_LS));
    bodies.push_back(BodyJson(platform->name, "platform", platform->shapes));
  }
  std::vector<geometry::CollisionShape> moving = mechanism.shapes;
  if (mechanism.handle_shape) moving.push_back(*mechanism.handle_shape);
  bodies.push_back(BodyJson("mechanism/" + mechanism.name, "mechanism", moving));
  return bodies;
}

// The true constraint: where the handle goes over the joint's range (a crank: one turn).
Json ConstraintJson(const config::MechanismSpec& mechanism) {
  Json constraint = Json::array();
  const double from = std::isfinite(mechanism.lower) ? mechanism.lower : 0.0;
  const double to =
      std::isfinite(mechanism.upper) ? mechanism.upper : std::max(kTwoPi, mechanism.target);
  const int points = mechanism.rotates() ? kArcPoints : 2;
  for (int k = 0; k < points; ++k) {
    const double opening = from + (to - from) * k / (points - 1);
    Append(&constraint, mechanism.OpeningMotion_W(opening) * mechanism.p_WH, kLengthDecimals);
  }
  return constraint;
}

// The frames: per shown row, the trace's values and every body's pose.
Json FramesJson(const Trace& trace, const TraceColumns& c, const geometry::KinematicChain& chain,
                const robot::RobotSpec& robot, const geometry::PlatformModel* platform,
                const config::MechanismSpec& mechanism, const std::vector<int>& shown_links,
                double rate_hz) {
  const std::vector<std::size_t> frame_rows = FrameRows(trace, c.time, rate_hz);
  Json t = Json::array(), opening = Json::array(), p_WH = Json::array(), f_WH = Json::array(),
       d_hat = Json::array(), valid = Json::array(), X_WB = Json::array();
  geometry::KinematicsData kinematics(chain);
  controller::VectorJ q(chain.num_joints());
  for (const std::size_t r : frame_rows) {
    const std::vector<double>& row = trace.rows[r];
    t.push_back(Rounded(row[c.time], kTimeDecimals));
    opening.push_back(Rounded(row[c.opening], kOpeningDecimals));
    Append(&p_WH, TraceColumns::At(row, c.p_WH), kLengthDecimals);
    Append(&f_WH, TraceColumns::At(row, c.f_WH), kForceDecimals);
    Append(&d_hat, TraceColumns::At(row, c.d_hat_W), kDirectionDecimals);
    valid.push_back(row[c.estimate_valid] != 0 ? 1 : 0);
    for (int i = 0; i < q.size(); ++i) q[i] = row[c.q[i]];
    if (!q.allFinite())
      throw ReplayError("a row at t = " + Formatted("%.3f", row[c.time]) +
                        " s has a joint angle that is not a finite number");
    Eigen::Isometry3d X_WA = robot.X_WB;  // the arm's base
    Eigen::Isometry3d X_WP = Eigen::Isometry3d::Identity();
    if (platform != nullptr) {
      X_WP = PlatformPose(row[c.base_x], row[c.base_y], row[c.base_yaw]);
      X_WA = X_WP * platform->X_PA;
    }
    geometry::ForwardKinematics(chain, X_WA, q, &kinematics);
    for (const int l : shown_links) AppendPose(&X_WB, kinematics.X_WL[l]);
    if (platform != nullptr) AppendPose(&X_WB, X_WP);
    AppendPose(&X_WB, mechanism.X_WM_at(row[c.opening]));
  }
  Json frames;
  frames["count"] = frame_rows.size();
  frames["t"] = std::move(t);
  frames["opening"] = std::move(opening);
  frames["p_WH"] = std::move(p_WH);
  frames["f_WH"] = std::move(f_WH);
  frames["d_hat_W"] = std::move(d_hat);
  frames["estimate_valid"] = std::move(valid);
  frames["X_WB"] = std::move(X_WB);
  return frames;
}

}  // namespace

Json BuildReplayData(const Trace& trace, const ReplayWorld& replay_world,
                     const ReplayOptions& options) {
  if (!(options.rate_hz > 0 && options.rate_hz <= 1000))
    throw ReplayError("the display rate must be in (0, 1000] Hz, got " +
                      Formatted("%g", options.rate_hz));
  const config::WorldSpec& world = replay_world.world;
  const config::MechanismSpec& mechanism = world.mechanisms.at(replay_world.mechanism_index);
  const robot::RobotSpec robot = world.RobotForTask(replay_world.mechanism_index);
  const geometry::KinematicChain chain = robot::LoadRobotChain(world.robot);
  const TraceColumns columns(trace, chain.num_joints(), world.path);
  std::optional<geometry::PlatformModel> platform;
  if (robot.mobile_base) platform = robot::LoadRobotPlatform(world.robot);
  const geometry::PlatformModel* platform_or_null = platform ? &*platform : nullptr;

  Json data;
  data["version"] = 1;
  data["meta"] = MetaJson(trace, world, mechanism, robot.mobile_base.has_value(), columns, options);
  data["static"] = StaticJson(world, "mechanism/" + mechanism.name);
  std::vector<int> shown_links;
  data["bodies"] = BodiesJson(chain, platform_or_null, world, mechanism, &shown_links, &data);
  data["constraint_W"] = ConstraintJson(mechanism);
  data["handle_closed_W"] = Json::array();
  Append(&data["handle_closed_W"], mechanism.p_WH, kLengthDecimals);
  data["frames"] = FramesJson(trace, columns, chain, robot, platform_or_null, mechanism,
                              shown_links, options.rate_hz);
  return data;
}

}  // namespace ajar::bench
