// Random mechanisms (random_mechanism.h). The drawing code below uses +, -, *, / and sqrt only, in
// an explicit order (own dot and cross products instead of Eigen's reductions, whose summation
// order may follow the SIMD width), and this file is compiled with -ffp-contract=off
// (sim/CMakeLists.txt), so the drawn numbers are the same on every IEEE 754 machine.
#include "ajar/scenario/random_mechanism.h"

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "ajar/config/world_file.h"
#include "ajar/geometry/kinematic_chain.h"
#include "ajar/robot/robot_model.h"
#include "ajar/robot/start_grasp.h"

namespace ajar::scenario {

using config::MechanismSpec;
using config::WorldSpec;
using robot::LoadRobotChain;
using robot::SolveStartGrasp;
using robot::StartGraspSeed;

namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kTwoPi = 2.0 * M_PI;
constexpr double kSweepStep_rad = 5.0 * kDeg;  // the base-clearance check's opening steps
constexpr double kSweepStep_m = 0.02;
constexpr double kSweepGrid_m = 0.05;          // body sample points at most this far apart

using Vec3 = Eigen::Vector3d;

// Portable vector arithmetic: a fixed order of operations.
double Dot(const Vec3& a, const Vec3& b) { return a.x() * b.x() + a.y() * b.y() + a.z() * b.z(); }
Vec3 Cross(const Vec3& a, const Vec3& b) {
  return Vec3(a.y() * b.z() - a.z() * b.y(), a.z() * b.x() - a.x() * b.z(),
              a.x() * b.y() - a.y() * b.x());
}
Vec3 Normalized(const Vec3& v) { return v / std::sqrt(Dot(v, v)); }

double Draw(PortableRandom& rng, const Range& range) { return rng.Uniform(range.min, range.max); }

// A unit vector uniform on the circle spanned by the orthonormal e1, e2, within the angle whose
// cosine is cos_max of e1 (cos_max <= -1: the whole circle). Rejection in the square.
Vec3 DirectionInPlane(PortableRandom& rng, const Vec3& e1, const Vec3& e2, double cos_max) {
  for (;;) {
    const double a = rng.Uniform(-1, 1), b = rng.Uniform(-1, 1);
    const double r2 = a * a + b * b;
    if (r2 > 1.0 || r2 < 1e-6) continue;
    const double r = std::sqrt(r2);
    if (a / r >= cos_max) return (a / r) * e1 + (b / r) * e2;
  }
}

// A unit vector uniform on the spherical cap of unit `centre` whose angular radius has cosine
// cos_max. Rejection in the cube: uniform in the ball, so uniform in direction.
Vec3 DirectionInCap(PortableRandom& rng, const Vec3& centre, double cos_max) {
  for (;;) {
    const Vec3 v(rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(-1, 1));
    const double r2 = Dot(v, v);
    if (r2 > 1.0 || r2 < 1e-6) continue;
    const Vec3 d = v / std::sqrt(r2);
    if (Dot(d, centre) >= cos_max) return d;
  }
}

// The frame a mechanism is built in: origin at its handle (closed), x into the furniture (away from
// the robot, horizontal), z up, y = z x x (the robot's left).
struct FrontFrame {
  Vec3 origin, x, y, z;
  Vec3 At(double fx, double fy, double fz) const { return origin + fx * x + fy * y + fz * z; }
  Eigen::Matrix3d R() const {
    Eigen::Matrix3d r;
    r.col(0) = x;
    r.col(1) = y;
    r.col(2) = z;
    return r;
  }
};

// Where the robot stands: the base origin, up (against gravity) and forward (the base's x axis made
// horizontal).
struct Placement {
  Vec3 p_WB, up, forward, left;
};

Placement RobotPlacement(const WorldSpec& world) {
  Placement p;
  p.p_WB = world.robot.X_WB.translation();
  const Eigen::Matrix3d R_WB = world.robot.X_WB.linear();
  p.up = Dot(world.gravity_W, world.gravity_W) > 0 ? Vec3(-Normalized(world.gravity_W))
                                                    : Vec3(R_WB.col(2));
  const Vec3 x_B = R_WB.col(0);
  const Vec3 forward = x_B - Dot(x_B, p.up) * p.up;
  if (Dot(forward, forward) < 1e-6)
    throw ConfigError(world.path + ": the robot base's x axis is vertical; random mechanisms are "
                      "placed in front of the base's x axis made horizontal");
  p.forward = Normalized(forward);
  p.left = Cross(p.up, p.forward);
  return p;
}

std::string Format(const char* format, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}
std::string Num(double value) { return Format("%.9g", value + 0.0); }  // no "-0"
std::string Vec(const Vec3& v) { return "[" + Num(v.x()) + ", " + Num(v.y()) + ", " + Num(v.z()) + "]"; }
std::string RangeText(const Range& r) { return "[" + Num(r.min) + ", " + Num(r.max) + "]"; }

// The moving body: one solid box, in the spec and in the draw's own record.
void SetBody(RandomMechanism* m, const Vec3& size_m, const Eigen::Isometry3d& X_WM, double mass_kg) {
  m->spec.SetBox(size_m, X_WM, mass_kg);
  m->body_size_m = size_m;
  m->X_WM = X_WM;
  m->mass_kg = mass_kg;
}

// The handle's shape: a cylinder of `radius_m` and `length_m` whose axis is the body frame M's
// `axis_M` (a unit axis of M, or the crank's knob along M's z), centred at p_MS.
geometry::CollisionShape HandleBar(double radius_m, double length_m, const Eigen::Matrix3d& R_MS,
                                   const Vec3& p_MS) {
  geometry::CollisionShape bar;
  bar.kind = geometry::CollisionShape::Kind::kCylinder;
  bar.radius_m = radius_m;
  bar.length_m = length_m;
  bar.X_LS = Eigen::Isometry3d::Identity();
  bar.X_LS.linear() = R_MS;
  bar.X_LS.translation() = p_MS;
  return bar;
}

// Rotations of a bar in the body frame M (whose axes are the front frame's for doors and drawers):
// along M's z (vertical), and along M's y (horizontal, across the front).
Eigen::Matrix3d AlongZ() { return Eigen::Matrix3d::Identity(); }
Eigen::Matrix3d AlongY() {
  Eigen::Matrix3d R;
  R << 1, 0, 0,   //
      0, 0, 1,    //
      0, -1, 0;   // columns: x_S = x_M, y_S = -z_M, z_S = y_M
  return R;
}

Eigen::Isometry3d Pose(const Eigen::Matrix3d& R, const Vec3& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R;
  X.translation() = p;
  return X;
}

// The kind, and its variant: hinge left / below, a crank's vertical axis. Drawn once per seed, so the
// kinds come in the proportions of their weights whatever the checks reject.
struct KindDraw {
  RandomMechanismKind kind = RandomMechanismKind::kSideDoor;
  bool first_variant = false;
};

KindDraw DrawKind(PortableRandom& rng, const RandomMechanismRanges& r) {
  const double weights[] = {r.weight_side_door, r.weight_flap_door, r.weight_drawer, r.weight_sash,
                            r.weight_crank};
  const RandomMechanismKind kinds[] = {RandomMechanismKind::kSideDoor, RandomMechanismKind::kFlapDoor,
                                       RandomMechanismKind::kDrawer, RandomMechanismKind::kSash,
                                       RandomMechanismKind::kCrank};
  double total = 0;
  for (double w : weights) total += w;
  double pick = rng.Uniform01() * total;
  KindDraw out;
  for (int i = 0; i < 5; ++i) {
    if (weights[i] <= 0) continue;
    out.kind = kinds[i];
    if (pick < weights[i]) break;
    pick -= weights[i];
  }
  double p_first = 0.5;  // drawers and sashes have no variant; the draw is made all the same
  if (out.kind == RandomMechanismKind::kSideDoor) p_first = r.left_hinge_probability;
  if (out.kind == RandomMechanismKind::kFlapDoor) p_first = r.hinge_below_probability;
  if (out.kind == RandomMechanismKind::kCrank) p_first = r.crank.vertical_axis_probability;
  out.first_variant = rng.Bernoulli(p_first);
  return out;
}

// One draw of everything but the kind, before any check.
RandomMechanism DrawOnce(PortableRandom& rng, const RandomMechanismRanges& r, const Placement& robot,
                         const KindDraw& kind, std::uint64_t seed) {
  RandomMechanism out;
  out.seed = seed;
  out.kind = kind.kind;
  MechanismSpec& s = out.spec;
  s.name = "random_" + std::to_string(seed);

  // Placement: the handle, then the front facing the base within front_yaw_max_deg.
  const double distance = Draw(rng, r.handle_distance_m);
  const Vec3 azimuth = DirectionInPlane(rng, robot.forward, robot.left,
                                        std::cos(r.handle_azimuth_max_deg * kDeg));
  const double handle_height = Draw(rng, r.handle_height_m);
  FrontFrame F;
  F.origin = robot.p_WB + distance * azimuth + handle_height * robot.up;
  const Vec3 toward_base = -azimuth;
  const Vec3 front_normal = DirectionInPlane(rng, toward_base, Cross(robot.up, toward_base),
                                             std::cos(r.front_yaw_max_deg * kDeg));
  F.x = -front_normal;
  F.z = robot.up;
  F.y = Cross(F.z, F.x);
  const double proud = Draw(rng, r.handle_proud_m);
  const double bar_length = Draw(rng, r.handle_bar_length_m);
  s.p_WH = F.origin;

  double path_m = 0;
  switch (out.kind) {
    case RandomMechanismKind::kSideDoor:
    case RandomMechanismKind::kFlapDoor: {
      const bool side = out.kind == RandomMechanismKind::kSideDoor;
      const DoorRanges& d = side ? r.side_door : r.flap_door;
      const bool first = kind.first_variant;
      const double sign = first ? 1.0 : -1.0;
      const double radius = Draw(rng, d.handle_radius_m);  // the handle's distance from the axis
      // The hinge lies on the panel's front face, the handle `proud` in front of it: this far along.
      const double along = std::sqrt(radius * radius - proud * proud);
      const double width = along + Draw(rng, d.edge_margin_m);  // hinge to free edge
      const double extent = Draw(rng, d.extent_along_hinge_m);
      const double t = d.thickness_m;
      const double mass = Draw(rng, d.mass_kg);
      s.type = MechanismSpec::Type::kRevolute;
      s.damping = Draw(rng, d.damping_Nms_per_rad);
      s.friction = Draw(rng, d.friction_Nm);
      s.spring_stiffness = Draw(rng, d.spring_Nm_per_rad);
      s.spring_preload = Draw(rng, d.preload_Nm);
      const double target_deg = Draw(rng, d.target_deg);
      s.target = target_deg * kDeg;
      s.lower = 0;
      s.upper = (target_deg + d.upper_beyond_target_deg) * kDeg;
      // The hinge lies on the panel's front face; positive rotation swings the handle towards the
      // robot (tangent at closed: -x mostly).
      if (side) {
        out.variant = first ? "hinge left" : "hinge right";
        s.p_WA = F.At(proud, sign * along, 0);
        s.axis_W = -sign * F.z;
        SetBody(&out, Vec3(t, width, extent),
                Pose(F.R(), F.At(proud + t / 2, sign * (along - width / 2), 0)), mass);
      } else {
        out.variant = first ? "hinge below (drop-down)" : "hinge above (lift-up flap)";
        s.p_WA = F.At(proud, 0, -sign * along);
        s.axis_W = -sign * F.y;
        SetBody(&out, Vec3(t, extent, width),
                Pose(F.R(), F.At(proud + t / 2, 0, -sign * (along - width / 2))), mass);
      }
      out.handle_radius_m = radius;
      path_m = radius * s.target;
      break;
    }
    case RandomMechanismKind::kDrawer:
    case RandomMechanismKind::kSash: {
      const bool drawer = out.kind == RandomMechanismKind::kDrawer;
      const DrawerRanges& d = drawer ? r.drawer : r.sash;
      const double depth = Draw(rng, d.depth_m);
      const double width = Draw(rng, d.width_m);
      const double height = Draw(rng, d.height_m);
      const double mass = Draw(rng, d.mass_kg);
      s.type = MechanismSpec::Type::kPrismatic;
      s.damping = Draw(rng, d.damping_Ns_per_m);
      s.friction = Draw(rng, d.friction_N);
      s.spring_stiffness = Draw(rng, d.spring_N_per_m);
      s.spring_preload = Draw(rng, d.preload_N);
      s.target = Draw(rng, d.target_m);
      s.lower = 0;
      s.upper = s.target + d.upper_beyond_target_m;
      out.variant = drawer ? "pulled horizontally" : "lifted vertically";
      s.axis_W = drawer ? Vec3(-F.x) : F.z;
      SetBody(&out, Vec3(depth, width, height), Pose(F.R(), F.At(proud + depth / 2, 0, 0)), mass);
      path_m = s.target;
      break;
    }
    case RandomMechanismKind::kCrank: {
      const CrankRanges& c = r.crank;
      const bool vertical = kind.first_variant;
      const double sign = rng.Bernoulli(0.5) ? 1.0 : -1.0;
      const double radius = Draw(rng, c.radius_m);
      const double mass = Draw(rng, c.mass_kg);
      s.type = MechanismSpec::Type::kContinuous;
      s.damping = Draw(rng, c.damping_Nms_per_rad);
      s.friction = Draw(rng, c.friction_Nm);
      s.spring_stiffness = 0;
      s.spring_preload = 0;
      s.target = Draw(rng, c.target_turns) * kTwoPi;
      s.lower = -std::numeric_limits<double>::infinity();
      s.upper = std::numeric_limits<double>::infinity();
      const double w = c.arm_width_m, t = c.arm_thickness_m;
      // The arm lies behind the handle knob (by `proud`), from the hub out along u to the handle.
      Vec3 u, normal;  // normal: out of the crank's plane, away from the robot's hand
      if (vertical) {
        out.variant = sign > 0 ? "vertical axis, counter-clockwise from above"
                               : "vertical axis, clockwise from above";
        u = DirectionInPlane(rng, F.x, F.y, -2.0);
        normal = -F.z;
        s.axis_W = sign * F.z;
      } else {
        out.variant = sign > 0 ? "horizontal axis, clockwise as the robot sees it"
                               : "horizontal axis, counter-clockwise as the robot sees it";
        u = DirectionInPlane(rng, F.y, F.z, -2.0);
        normal = F.x;
        s.axis_W = sign * F.x;
      }
      s.p_WA = s.p_WH + proud * normal - radius * u;
      Eigen::Matrix3d R;
      R.col(0) = u;
      R.col(1) = Cross(normal, u);
      R.col(2) = normal;
      SetBody(&out, Vec3(radius + w, w, t), Pose(R, s.p_WA + (radius / 2) * u + (t / 2) * normal), mass);
      // The knob: from the arm's face out to the handle point, along the axis.
      const Vec3 p_MH = out.X_WM.inverse() * s.p_WH;
      s.handle_shape = HandleBar(r.handle_bar_radius_m, proud, AlongZ(),
                                 Vec3(p_MH.x(), p_MH.y(), p_MH.z() + proud / 2));
      out.handle_radius_m = radius;
      path_m = radius * s.target;
      break;
    }
  }
  if (out.kind != RandomMechanismKind::kCrank) {
    // A bar centred on the handle point: vertical on a side door, horizontal on the rest.
    const Vec3 p_MH = out.X_WM.inverse() * s.p_WH;
    const bool vertical = out.kind == RandomMechanismKind::kSideDoor;
    s.handle_shape = HandleBar(r.handle_bar_radius_m, bar_length, vertical ? AlongZ() : AlongY(), p_MH);
  }

  out.initial_tangent_W = s.type == MechanismSpec::Type::kPrismatic
                              ? s.axis_W
                              : Normalized(Cross(s.axis_W, Vec3(s.p_WH - s.p_WA)));
  s.initial_direction_W = DirectionInCap(rng, out.initial_tangent_W,
                                         std::cos(r.initial_direction_max_error_deg * kDeg));
  out.initial_direction_error_deg =
      std::acos(std::clamp(Dot(s.initial_direction_W, out.initial_tangent_W), -1.0, 1.0)) / kDeg;
  s.time_limit_s = r.time_limit_base_s + r.time_limit_per_m_s * path_m;
  return out;
}

// Where a point of the moving body is at opening q.
Vec3 Moved(const MechanismSpec& s, const Vec3& p_W, double q) { return s.OpeningMotion_W(q) * p_W; }

// The openings a check visits: 0 .. last in equal steps of at most `step`.
std::vector<double> Openings(double last, double step) {
  const int n = std::max(1, static_cast<int>(std::ceil(last / step)));
  std::vector<double> q(n + 1);
  for (int k = 0; k <= n; ++k) q[k] = last * k / n;
  return q;
}

// Empty if the body keeps clear of the base's vertical line; else why not.
std::string CheckBaseClearance(const RandomMechanism& m, const RandomMechanismRanges& r,
                               const Placement& robot) {
  const MechanismSpec& s = m.spec;
  std::vector<Vec3> points;
  int n[3];
  for (int i = 0; i < 3; ++i)
    n[i] = std::max(1, static_cast<int>(std::ceil(m.body_size_m[i] / kSweepGrid_m)));
  for (int i = 0; i <= n[0]; ++i)
    for (int j = 0; j <= n[1]; ++j)
      for (int k = 0; k <= n[2]; ++k) {
        const Vec3 p_M(m.body_size_m.x() * (static_cast<double>(i) / n[0] - 0.5),
                       m.body_size_m.y() * (static_cast<double>(j) / n[1] - 0.5),
                       m.body_size_m.z() * (static_cast<double>(k) / n[2] - 0.5));
        points.push_back(m.X_WM * p_M);
      }
  const bool rotates = s.type != MechanismSpec::Type::kPrismatic;
  const double last = std::isfinite(s.upper) ? s.upper : kTwoPi;
  for (double q : Openings(last, rotates ? kSweepStep_rad : kSweepStep_m)) {
    for (const Vec3& p : points) {
      const Vec3 d = Moved(s, p, q) - robot.p_WB;
      const Vec3 horizontal = d - Dot(d, robot.up) * robot.up;
      if (Dot(horizontal, horizontal) < r.base_clearance_m * r.base_clearance_m)
        return "body passes within " + Num(r.base_clearance_m) + " m of the robot base's axis at opening " +
               (rotates ? Format("%.0f deg", q / kDeg) : Format("%.3f m", q));
    }
  }
  return "";
}

// Empty if the start grasp is solvable along the handle's path to the target, with the margin at
// both ends; else why not.
std::string CheckReach(const RandomMechanism& m, const RandomMechanismRanges& r, const WorldSpec& world,
                       const geometry::KinematicChain& chain) {
  const MechanismSpec& s = m.spec;
  const bool rotates = s.type != MechanismSpec::Type::kPrismatic;
  const std::vector<double> openings =
      Openings(s.target, rotates ? r.reach_path_step_deg * kDeg : r.reach_path_step_m);
  controller::VectorJ q = StartGraspSeed(chain, world.robot, s.p_WH);  // the episode's start
  auto at = [&](double opening) {
    return rotates ? Format("%.0f deg", opening / kDeg) : Format("%.3f m", opening);
  };
  for (std::size_t k = 0; k < openings.size(); ++k) {
    const Vec3 p_WH = Moved(s, s.p_WH, openings[k]);
    const auto solution = SolveStartGrasp(chain, world.robot, p_WH, q);
    if (!solution) return "handle out of reach at opening " + at(openings[k]);
    q = solution->q;
    if (k == 0 || k + 1 == openings.size()) {
      const Vec3 out = p_WH - world.robot.X_WB.translation();
      const Vec3 p_margin = p_WH + r.reach_margin_m * Normalized(out);
      if (!SolveStartGrasp(chain, world.robot, p_margin, q))
        return "no " + Num(r.reach_margin_m) + " m reach margin at opening " + at(openings[k]);
    }
  }
  return "";
}

void Require(bool ok, const std::string& field, const std::string& expected) {
  if (!ok) throw std::invalid_argument("random mechanism ranges: field '" + field + "': expected " + expected);
}
void RequireRange(const Range& range, const std::string& field, double lo, double hi) {
  Require(std::isfinite(range.min) && std::isfinite(range.max) && lo <= range.min &&
              range.min <= range.max && range.max <= hi,
          field, "min <= max within [" + Num(lo) + ", " + Num(hi) + "], got " + RangeText(range));
}
void RequireValue(double value, const std::string& field, double lo, double hi) {
  Require(std::isfinite(value) && lo <= value && value <= hi, field,
          "a value in [" + Num(lo) + ", " + Num(hi) + "], got " + Num(value));
}

void ValidateDoor(const DoorRanges& d, const std::string& name) {
  RequireRange(d.handle_radius_m, name + ".handle_radius_m", 0.01, 5);
  RequireRange(d.edge_margin_m, name + ".edge_margin_m", 0.001, 1);
  RequireRange(d.extent_along_hinge_m, name + ".extent_along_hinge_m", 0.01, 5);
  RequireValue(d.thickness_m, name + ".thickness_m", 0.001, 1);
  RequireRange(d.mass_kg, name + ".mass_kg", 0.001, 1000);
  RequireRange(d.damping_Nms_per_rad, name + ".damping_Nms_per_rad", 0, 1e4);
  RequireRange(d.friction_Nm, name + ".friction_Nm", 0, 1e4);
  RequireRange(d.spring_Nm_per_rad, name + ".spring_Nm_per_rad", 0, 1e4);
  RequireRange(d.preload_Nm, name + ".preload_Nm", 0, 1e4);
  RequireRange(d.target_deg, name + ".target_deg", 1e-3, 180);
  RequireValue(d.upper_beyond_target_deg, name + ".upper_beyond_target_deg", 0, 180);
}

void ValidateDrawer(const DrawerRanges& d, const std::string& name) {
  RequireRange(d.depth_m, name + ".depth_m", 0.001, 10);
  RequireRange(d.width_m, name + ".width_m", 0.001, 10);
  RequireRange(d.height_m, name + ".height_m", 0.001, 10);
  RequireRange(d.mass_kg, name + ".mass_kg", 0.001, 1000);
  RequireRange(d.damping_Ns_per_m, name + ".damping_Ns_per_m", 0, 1e4);
  RequireRange(d.friction_N, name + ".friction_N", 0, 1e4);
  RequireRange(d.spring_N_per_m, name + ".spring_N_per_m", 0, 1e5);
  RequireRange(d.preload_N, name + ".preload_N", 0, 1e4);
  RequireRange(d.target_m, name + ".target_m", 1e-3, 4);
  RequireValue(d.upper_beyond_target_m, name + ".upper_beyond_target_m", 0, 1);
}

std::string DoorText(const DoorRanges& d, const std::string& name) {
  return "#   " + name + ": handle_radius_m " + RangeText(d.handle_radius_m) + ", edge_margin_m " +
         RangeText(d.edge_margin_m) + ", extent_along_hinge_m " + RangeText(d.extent_along_hinge_m) +
         ", thickness_m " + Num(d.thickness_m) + "\n#     mass_kg " + RangeText(d.mass_kg) +
         ", damping_Nms_per_rad " + RangeText(d.damping_Nms_per_rad) + ", friction_Nm " +
         RangeText(d.friction_Nm) + ", spring_Nm_per_rad " + RangeText(d.spring_Nm_per_rad) +
         ", preload_Nm " + RangeText(d.preload_Nm) + "\n#     target_deg " + RangeText(d.target_deg) +
         ", upper_beyond_target_deg " + Num(d.upper_beyond_target_deg) + "\n";
}

std::string DrawerText(const DrawerRanges& d, const std::string& name) {
  return "#   " + name + ": depth_m " + RangeText(d.depth_m) + ", width_m " + RangeText(d.width_m) +
         ", height_m " + RangeText(d.height_m) + "\n#     mass_kg " + RangeText(d.mass_kg) +
         ", damping_Ns_per_m " + RangeText(d.damping_Ns_per_m) + ", friction_N " +
         RangeText(d.friction_N) + ", spring_N_per_m " + RangeText(d.spring_N_per_m) + ", preload_N " +
         RangeText(d.preload_N) + "\n#     target_m " + RangeText(d.target_m) +
         ", upper_beyond_target_m " + Num(d.upper_beyond_target_m) + "\n";
}

// Roll, pitch, yaw (about fixed x, y, z; R = Rz Ry Rx), degrees, as world files write a pose.
Vec3 RpyDeg(const Eigen::Matrix3d& R) {
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  double roll, yaw;
  if (std::abs(R(2, 0)) > 1.0 - 1e-12) {
    yaw = 0;
    roll = std::atan2(-R(1, 2), R(1, 1));
  } else {
    roll = std::atan2(R(2, 1), R(2, 2));
    yaw = std::atan2(R(1, 0), R(0, 0));
  }
  return Vec3(roll, pitch, yaw) / kDeg;
}

}  // namespace

RandomMechanismRanges ShippedRandomMechanismRanges() {
  RandomMechanismRanges r;
  r.weight_side_door = 0.30;
  r.weight_flap_door = 0.15;
  r.weight_drawer = 0.25;
  r.weight_sash = 0.15;
  r.weight_crank = 0.15;
  r.left_hinge_probability = 0.5;
  r.hinge_below_probability = 0.5;

  r.handle_distance_m = {0.45, 0.75};
  r.handle_height_m = {0.15, 0.75};
  r.handle_azimuth_max_deg = 60;
  r.front_yaw_max_deg = 20;
  r.handle_proud_m = {0.04, 0.07};
  r.handle_bar_radius_m = 0.012;
  r.handle_bar_length_m = {0.10, 0.20};

  r.side_door.handle_radius_m = {0.25, 0.60};
  r.side_door.edge_margin_m = {0.03, 0.08};
  r.side_door.extent_along_hinge_m = {0.35, 0.80};
  r.side_door.thickness_m = 0.02;
  r.side_door.mass_kg = {1.0, 6.0};
  r.side_door.damping_Nms_per_rad = {0.0, 1.0};
  r.side_door.friction_Nm = {0.0, 1.5};
  r.side_door.spring_Nm_per_rad = {0.0, 3.0};
  r.side_door.preload_Nm = {0.0, 1.5};
  r.side_door.target_deg = {45, 80};
  r.side_door.upper_beyond_target_deg = 20;

  r.flap_door = r.side_door;
  r.flap_door.handle_radius_m = {0.25, 0.45};
  r.flap_door.extent_along_hinge_m = {0.35, 0.60};
  r.flap_door.mass_kg = {0.5, 3.0};

  r.drawer.depth_m = {0.30, 0.50};
  r.drawer.width_m = {0.30, 0.60};
  r.drawer.height_m = {0.10, 0.25};
  r.drawer.mass_kg = {0.5, 5.0};
  r.drawer.damping_Ns_per_m = {0.0, 10.0};
  r.drawer.friction_N = {0.0, 8.0};
  r.drawer.spring_N_per_m = {0.0, 20.0};
  r.drawer.preload_N = {0.0, 5.0};
  r.drawer.target_m = {0.15, 0.30};
  r.drawer.upper_beyond_target_m = 0.05;

  r.sash.depth_m = {0.02, 0.02};
  r.sash.width_m = {0.30, 0.60};
  r.sash.height_m = {0.20, 0.40};
  r.sash.mass_kg = {0.5, 3.0};
  r.sash.damping_Ns_per_m = {0.0, 10.0};
  r.sash.friction_N = {0.0, 4.0};
  r.sash.spring_N_per_m = {0.0, 10.0};
  r.sash.preload_N = {0.0, 3.0};
  r.sash.target_m = {0.15, 0.30};
  r.sash.upper_beyond_target_m = 0.05;

  r.crank.radius_m = {0.08, 0.15};
  r.crank.arm_width_m = 0.03;
  r.crank.arm_thickness_m = 0.02;
  r.crank.mass_kg = {0.2, 1.0};
  r.crank.damping_Nms_per_rad = {0.0, 0.2};
  r.crank.friction_Nm = {0.1, 1.0};
  r.crank.target_turns = {0.5, 1.0};
  r.crank.vertical_axis_probability = 0.5;

  r.initial_direction_max_error_deg = 30;
  r.time_limit_base_s = 5;
  r.time_limit_per_m_s = 20;

  r.max_force_share = 0.6;
  r.reach_margin_m = 0.05;
  r.reach_path_step_deg = 10;
  r.reach_path_step_m = 0.05;
  r.base_clearance_m = 0.25;
  r.max_attempts = 200;
  return r;
}

void ValidateRanges(const RandomMechanismRanges& r) {
  const double weights[] = {r.weight_side_door, r.weight_flap_door, r.weight_drawer, r.weight_sash,
                            r.weight_crank};
  double total = 0;
  for (double w : weights) {
    RequireValue(w, "weight_*", 0, 1e6);
    total += w;
  }
  Require(total > 0, "weight_*", "at least one kind with a weight > 0");
  RequireValue(r.left_hinge_probability, "left_hinge_probability", 0, 1);
  RequireValue(r.hinge_below_probability, "hinge_below_probability", 0, 1);
  RequireRange(r.handle_distance_m, "handle_distance_m", 0, 10);
  RequireRange(r.handle_height_m, "handle_height_m", -10, 10);
  RequireValue(r.handle_azimuth_max_deg, "handle_azimuth_max_deg", 0, 180);
  RequireValue(r.front_yaw_max_deg, "front_yaw_max_deg", 0, 90);
  RequireRange(r.handle_proud_m, "handle_proud_m", 0.005, 1);
  RequireValue(r.handle_bar_radius_m, "handle_bar_radius_m", 0.001, 0.1);
  RequireRange(r.handle_bar_length_m, "handle_bar_length_m", 0.001, 1);
  ValidateDoor(r.side_door, "side_door");
  ValidateDoor(r.flap_door, "flap_door");
  for (const auto& [door, name] : {std::pair{&r.side_door, "side_door"}, std::pair{&r.flap_door, "flap_door"}})
    Require(door->handle_radius_m.min > r.handle_proud_m.max, std::string(name) + ".handle_radius_m",
            "a minimum above handle_proud_m's maximum (the handle stands proud of a hinge on the front face)");
  ValidateDrawer(r.drawer, "drawer");
  ValidateDrawer(r.sash, "sash");
  RequireRange(r.crank.radius_m, "crank.radius_m", 0.01, 5);
  RequireValue(r.crank.arm_width_m, "crank.arm_width_m", 0.001, 1);
  RequireValue(r.crank.arm_thickness_m, "crank.arm_thickness_m", 0.001, 1);
  RequireRange(r.crank.mass_kg, "crank.mass_kg", 0.001, 1000);
  RequireRange(r.crank.damping_Nms_per_rad, "crank.damping_Nms_per_rad", 0, 1e4);
  RequireRange(r.crank.friction_Nm, "crank.friction_Nm", 0, 1e4);
  RequireRange(r.crank.target_turns, "crank.target_turns", 1e-3, 100);
  RequireValue(r.crank.vertical_axis_probability, "crank.vertical_axis_probability", 0, 1);
  RequireValue(r.initial_direction_max_error_deg, "initial_direction_max_error_deg", 0, 180);
  RequireValue(r.time_limit_base_s, "time_limit_base_s", 0, 3600);
  RequireValue(r.time_limit_per_m_s, "time_limit_per_m_s", 0, 3600);
  Require(r.time_limit_base_s > 0 || r.time_limit_per_m_s > 0, "time_limit_base_s",
          "a positive time limit");
  RequireValue(r.max_force_share, "max_force_share", 0, 1);
  RequireValue(r.reach_margin_m, "reach_margin_m", 0, 1);
  RequireValue(r.reach_path_step_deg, "reach_path_step_deg", 0.1, 180);
  RequireValue(r.reach_path_step_m, "reach_path_step_m", 0.001, 1);
  RequireValue(r.base_clearance_m, "base_clearance_m", 0, 10);
  Require(r.max_attempts >= 1 && r.max_attempts <= 100000, "max_attempts",
          "an integer in [1, 100000], got " + std::to_string(r.max_attempts));
}

const char* ToString(RandomMechanismKind kind) {
  switch (kind) {
    case RandomMechanismKind::kSideDoor: return "side-door";
    case RandomMechanismKind::kFlapDoor: return "flap-door";
    case RandomMechanismKind::kDrawer: return "drawer";
    case RandomMechanismKind::kSash: return "sash";
    case RandomMechanismKind::kCrank: return "crank";
  }
  return "?";
}

double RequiredHandleForce_N(const MechanismSpec& spec, double mass_kg, const Eigen::Vector3d& p_WC,
                             const Eigen::Vector3d& gravity_W) {
  const Vec3& a = spec.axis_W;
  const double travel = std::isfinite(spec.upper) ? spec.upper : spec.target;
  const double spring = spec.spring_preload + spec.spring_stiffness * travel;
  if (spec.type == MechanismSpec::Type::kPrismatic)
    return mass_kg * std::abs(Dot(gravity_W, a)) + spec.friction + spring;
  auto off_axis = [&](const Vec3& v) { return Vec3(v - Dot(v, a) * a); };
  const Vec3 r_H = off_axis(spec.p_WH - spec.p_WA);
  const Vec3 r_C = off_axis(p_WC - spec.p_WA);
  const Vec3 g_perp = off_axis(gravity_W);
  const double weight_Nm = mass_kg * std::sqrt(Dot(g_perp, g_perp)) * std::sqrt(Dot(r_C, r_C));
  return (weight_Nm + spec.friction + spring) / std::sqrt(Dot(r_H, r_H));
}

double GravityOpeningForce(const MechanismSpec& spec, double mass_kg, const Eigen::Vector3d& p_WC,
                           const Eigen::Vector3d& gravity_W) {
  const Vec3 weight = mass_kg * gravity_W;
  if (spec.type == MechanismSpec::Type::kPrismatic) return Dot(weight, spec.axis_W);
  return Dot(spec.axis_W, Cross(Vec3(p_WC - spec.p_WA), weight));
}

RandomMechanism DrawRandomMechanism(std::uint64_t seed, const RandomMechanismRanges& ranges,
                                    const WorldSpec& world) {
  ValidateRanges(ranges);
  const Placement robot = RobotPlacement(world);
  const geometry::KinematicChain chain = LoadRobotChain(world.robot);
  const double force_limit_N = world.params.force_limit.limit_N;

  PortableRandom rng(seed);
  const KindDraw kind = DrawKind(rng, ranges);
  std::vector<std::string> rejections;
  for (int attempt = 1; attempt <= ranges.max_attempts; ++attempt) {
    RandomMechanism m = DrawOnce(rng, ranges, robot, kind, seed);
    m.attempt = attempt;
    m.force_limit_N = force_limit_N;
    m.required_force_N = RequiredHandleForce_N(m.spec, m.mass_kg, m.X_WM.translation(), world.gravity_W);
    std::string why;
    if (m.required_force_N > ranges.max_force_share * force_limit_N)
      why = "needs " + Format("%.1f", m.required_force_N) + " N at the handle, more than " +
            Num(ranges.max_force_share) + " of the " + Num(force_limit_N) + " N force limit";
    if (why.empty()) {
      // Closed means at rest: what gravity and the spring leave must be held by friction, or, towards
      // closing, by the stop at 0 (a crank has none).
      const double drive = GravityOpeningForce(m.spec, m.mass_kg, m.X_WM.translation(), world.gravity_W) -
                           m.spec.spring_preload;
      const bool stop_at_closed = m.spec.lower == 0;
      if (drive > m.spec.friction || (!stop_at_closed && -drive > m.spec.friction))
        why = std::string("does not rest when closed: gravity and spring drive it ") +
              (drive > 0 ? "open" : "shut") + " with " + Format("%.2f", std::abs(drive)) +
              (m.spec.rotates() ? " N m" : " N") + " against " + Format("%.2f", m.spec.friction) +
              " of friction";
    }
    if (why.empty()) why = CheckBaseClearance(m, ranges, robot);
    if (why.empty()) why = CheckReach(m, ranges, world, chain);
    if (why.empty()) {
      m.rejections = std::move(rejections);
      return m;
    }
    rejections.push_back(std::string(ToString(m.kind)) + ", " + m.variant + ": " + why);
  }
  throw ConfigError(world.path + ": no random mechanism for seed " + std::to_string(seed) +
                    " passed the checks in " + std::to_string(ranges.max_attempts) +
                    " draws (is the robot's reach in the ranges? last: " + rejections.back() + ")");
}

WorldSpec RandomMechanismWorld(const WorldSpec& world, const RandomMechanism& drawn) {
  WorldSpec out = world;
  out.furniture.clear();
  out.mechanisms = {drawn.spec};
  return out;
}

std::string DescribeRanges(const RandomMechanismRanges& r) {
  std::string t;
  t += "# Random mechanism ranges (uniform on [min, max]; worlds/README.md, \"Random mechanisms\"):\n";
  t += "#   kind weights: side_door " + Num(r.weight_side_door) + ", flap_door " + Num(r.weight_flap_door) +
       ", drawer " + Num(r.weight_drawer) + ", sash " + Num(r.weight_sash) + ", crank " +
       Num(r.weight_crank) + "; left_hinge_probability " + Num(r.left_hinge_probability) +
       ", hinge_below_probability " + Num(r.hinge_below_probability) + "\n";
  t += "#   placement: handle_distance_m " + RangeText(r.handle_distance_m) + ", handle_height_m " +
       RangeText(r.handle_height_m) + ", handle_azimuth_max_deg " + Num(r.handle_azimuth_max_deg) +
       ", front_yaw_max_deg " + Num(r.front_yaw_max_deg) + ", handle_proud_m " +
       RangeText(r.handle_proud_m) + ", handle_bar_radius_m " + Num(r.handle_bar_radius_m) +
       ", handle_bar_length_m " + RangeText(r.handle_bar_length_m) + "\n";
  t += DoorText(r.side_door, "side_door");
  t += DoorText(r.flap_door, "flap_door");
  t += DrawerText(r.drawer, "drawer");
  t += DrawerText(r.sash, "sash");
  t += "#   crank: radius_m " + RangeText(r.crank.radius_m) + ", arm_width_m " + Num(r.crank.arm_width_m) +
       ", arm_thickness_m " + Num(r.crank.arm_thickness_m) + ", mass_kg " + RangeText(r.crank.mass_kg) +
       "\n#     damping_Nms_per_rad " + RangeText(r.crank.damping_Nms_per_rad) + ", friction_Nm " +
       RangeText(r.crank.friction_Nm) + ", target_turns " + RangeText(r.crank.target_turns) +
       ", vertical_axis_probability " + Num(r.crank.vertical_axis_probability) + "\n";
  t += "#   task: initial_direction_max_error_deg " + Num(r.initial_direction_max_error_deg) +
       ", time_limit_s = " + Num(r.time_limit_base_s) + " + " + Num(r.time_limit_per_m_s) +
       " * handle path to the target in m\n";
  t += "#   checks: max_force_share " + Num(r.max_force_share) + ", reach_margin_m " +
       Num(r.reach_margin_m) + ", reach_path_step_deg " + Num(r.reach_path_step_deg) +
       ", reach_path_step_m " + Num(r.reach_path_step_m) + ", base_clearance_m " +
       Num(r.base_clearance_m) + ", max_attempts " + std::to_string(r.max_attempts) + "\n";
  return t;
}

std::string DescribeMechanism(const RandomMechanism& m) {
  const MechanismSpec& s = m.spec;
  const bool prismatic = s.type == MechanismSpec::Type::kPrismatic;
  const bool crank = s.type == MechanismSpec::Type::kContinuous;
  std::string t;
  t += "# Seed " + std::to_string(m.seed) + ": " + ToString(m.kind) + ", " + m.variant;
  if (m.handle_radius_m > 0) t += ", handle radius " + Format("%.3f", m.handle_radius_m) + " m";
  t += "\n#   drawn at attempt " + std::to_string(m.attempt) + "; static handle force needed at most " +
       Format("%.1f", m.required_force_N) + " N of the " + Num(m.force_limit_N) +
       " N limit; first guess " + Format("%.1f", m.initial_direction_error_deg) +
       " deg off the true tangent " + Vec(m.initial_tangent_W) + "\n";
  for (std::size_t i = 0; i < m.rejections.size(); ++i)
    t += "#   attempt " + std::to_string(i + 1) + " redrawn: " + m.rejections[i] + "\n";
  auto pose = [](const Eigen::Isometry3d& X) {
    return "{xyz_m: " + Vec(X.translation()) + ", rpy_deg: " + Vec(RpyDeg(X.linear())) + "}";
  };
  t += "mechanisms:\n";
  t += "  - name: " + s.name + "\n";
  t += std::string("    type: ") + (prismatic ? "prismatic" : crank ? "continuous" : "revolute") + "\n";
  t += "    axis: " + Vec(s.axis_W) + "\n";
  if (!prismatic) t += "    axis_point_m: " + Vec(s.p_WA) + "\n";
  t += "    handle:\n";
  t += "      point_m: " + Vec(s.p_WH) + "\n";
  if (s.handle_shape)
    t += "      shape: {radius_m: " + Num(s.handle_shape->radius_m) + ", length_m: " +
         Num(s.handle_shape->length_m) + ", pose: " + pose(m.X_WM * s.handle_shape->X_LS) + "}\n";
  t += "    body: {size_m: " + Vec(m.body_size_m) + ", pose: " + pose(m.X_WM) + "}\n";
  t += "    mass_kg: " + Num(m.mass_kg) + "\n";
  if (prismatic) {
    t += "    damping_Ns_per_m: " + Num(s.damping) + "\n";
    t += "    friction_N: " + Num(s.friction) + "\n";
    t += "    spring_N_per_m: " + Num(s.spring_stiffness) + "\n";
    t += "    preload_N: " + Num(s.spring_preload) + "\n";
    t += "    lower_m: " + Num(s.lower) + "\n";
    t += "    upper_m: " + Num(s.upper) + "\n";
    t += "    task: {target_m: " + Num(s.target);
  } else {
    t += "    damping_Nms_per_rad: " + Num(s.damping) + "\n";
    t += "    friction_Nm: " + Num(s.friction) + "\n";
    t += "    spring_Nm_per_rad: " + Num(s.spring_stiffness) + "\n";
    t += "    preload_Nm: " + Num(s.spring_preload) + "\n";
    if (crank) {
      t += "    task: {target_turns: " + Num(s.target / kTwoPi);
    } else {
      t += "    lower_deg: " + Num(s.lower / kDeg) + "\n";
      t += "    upper_deg: " + Num(s.upper / kDeg) + "\n";
      t += "    task: {target_deg: " + Num(s.target / kDeg);
    }
  }
  t += ", time_limit_s: " + Num(s.time_limit_s) + ", initial_direction: " + Vec(s.initial_direction_W) +
       "}\n";
  return t;
}

}  // namespace ajar::scenario
