// The draw (draw.h): a value is min + (max - min) u, a direction is found by rejection with square
// roots only, in the order of operations written here (portable_math.h).
#include "draw.h"

#include <algorithm>
#include <limits>
#include <string>

#include "ajar/controller/config_error.h"

namespace ajar::scenario::internal {
namespace {

using config::MechanismSpec;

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

// The handle point and the mechanism's front, drawn first for every kind.
struct Front {
  FrontFrame F;
  double proud = 0;       // the handle point in front of the body's front face
  double bar_length = 0;  // the handle bar's (drawn for a crank too, unused there)
};

// The handle (distance, azimuth, height), then the front facing the base within front_yaw_max_deg.
Front DrawFront(PortableRandom& rng, const RandomMechanismRanges& r, const Placement& robot) {
  const double distance = Draw(rng, r.handle_distance_m);
  const Vec3 azimuth = DirectionInPlane(rng, robot.forward, robot.left,
                                        std::cos(r.handle_azimuth_max_deg * kDeg));
  const double handle_height = Draw(rng, r.handle_height_m);
  Front front;
  FrontFrame& F = front.F;
  F.origin = robot.p_WB + distance * azimuth + handle_height * robot.up;
  const Vec3 toward_base = -azimuth;
  const Vec3 front_normal = DirectionInPlane(rng, toward_base, Cross(robot.up, toward_base),
                                             std::cos(r.front_yaw_max_deg * kDeg));
  F.x = -front_normal;
  F.z = robot.up;
  F.y = Cross(F.z, F.x);
  front.proud = Draw(rng, r.handle_proud_m);
  front.bar_length = Draw(rng, r.handle_bar_length_m);
  return front;
}

// The moving body: one solid box, in the spec and in the draw's own record.
void SetBody(RandomMechanism* m, const Vec3& size_m, const Eigen::Isometry3d& X_WM,
             double mass_kg) {
  m->spec.SetBox(size_m, X_WM, mass_kg);
  m->body_size_m = size_m;
  m->X_WM = X_WM;
  m->mass_kg = mass_kg;
}

// The handle's shape: a cylinder of `radius_m` and `length_m` whose axis is the z axis of S, at
// R_MS and p_MS in the body frame M.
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

// A side door (`side`) or a flap door, its hinge on the left / below when `first`. The hinge lies
// on the panel's front face; positive rotation swings the handle towards the robot (tangent at
// closed: -x mostly). Returns the handle's path to the target, m.
double DrawDoor(PortableRandom& rng, const DoorRanges& d, bool side, bool first, const Front& front,
                RandomMechanism* out) {
  MechanismSpec& s = out->spec;
  const FrontFrame& F = front.F;
  const double proud = front.proud;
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
  if (side) {
    out->variant = first ? "hinge left" : "hinge right";
    s.p_WA = F.At(proud, sign * along, 0);
    s.axis_W = -sign * F.z;
    SetBody(out, Vec3(t, width, extent),
            Pose(F.R(), F.At(proud + t / 2, sign * (along - width / 2), 0)), mass);
  } else {
    out->variant = first ? "hinge below (drop-down)" : "hinge above (lift-up flap)";
    s.p_WA = F.At(proud, 0, -sign * along);
    s.axis_W = -sign * F.y;
    SetBody(out, Vec3(t, extent, width),
            Pose(F.R(), F.At(proud + t / 2, 0, -sign * (along - width / 2))), mass);
  }
  out->handle_radius_m = radius;
  return radius * s.target;
}

// A drawer (pulled towards the robot) or a sash (lifted). Returns the handle's path to the target, m.
double DrawDrawer(PortableRandom& rng, const DrawerRanges& d, bool drawer, const Front& front,
                  RandomMechanism* out) {
  MechanismSpec& s = out->spec;
  const FrontFrame& F = front.F;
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
  out->variant = drawer ? "pulled horizontally" : "lifted vertically";
  s.axis_W = drawer ? Vec3(-F.x) : F.z;
  SetBody(out, Vec3(depth, width, height), Pose(F.R(), F.At(front.proud + depth / 2, 0, 0)), mass);
  return s.target;
}

// A crank about a vertical axis (`vertical`) or one facing the robot, turning either way: an arm
// behind the handle knob from the hub out to the handle. Returns the handle's path to the target, m.
double DrawCrank(PortableRandom& rng, const CrankRanges& c, bool vertical, double knob_radius_m,
                 const Front& front, RandomMechanism* out) {
  MechanismSpec& s = out->spec;
  const FrontFrame& F = front.F;
  const double proud = front.proud;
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
    out->variant = sign > 0 ? "vertical axis, counter-clockwise from above"
                            : "vertical axis, clockwise from above";
    u = DirectionInPlane(rng, F.x, F.y, -2.0);
    normal = -F.z;
    s.axis_W = sign * F.z;
  } else {
    out->variant = sign > 0 ? "horizontal axis, clockwise as the robot sees it"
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
  SetBody(out, Vec3(radius + w, w, t), Pose(R, s.p_WA + (radius / 2) * u + (t / 2) * normal), mass);
  // The knob: from the arm's face out to the handle point, along the axis.
  const Vec3 p_MH = out->X_WM.inverse() * s.p_WH;
  s.handle_shape =
      HandleBar(knob_radius_m, proud, AlongZ(), Vec3(p_MH.x(), p_MH.y(), p_MH.z() + proud / 2));
  out->handle_radius_m = radius;
  return radius * s.target;
}

// The task: the first direction guess on its cap around the true initial tangent, the time limit.
void DrawTask(PortableRandom& rng, const RandomMechanismRanges& r, double path_m,
              RandomMechanism* out) {
  MechanismSpec& s = out->spec;
  out->initial_tangent_W = s.type == MechanismSpec::Type::kPrismatic
                               ? s.axis_W
                               : Normalized(Cross(s.axis_W, Vec3(s.p_WH - s.p_WA)));
  s.initial_direction_W = DirectionInCap(rng, out->initial_tangent_W,
                                         std::cos(r.initial_direction_max_error_deg * kDeg));
  out->initial_direction_error_deg =
      std::acos(std::clamp(Dot(s.initial_direction_W, out->initial_tangent_W), -1.0, 1.0)) / kDeg;
  s.time_limit_s = r.time_limit_base_s + r.time_limit_per_m_s * path_m;
}

}  // namespace

Placement RobotPlacement(const config::WorldSpec& world) {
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

KindDraw DrawKind(PortableRandom& rng, const RandomMechanismRanges& r) {
  const double weights[] = {r.weight_side_door, r.weight_flap_door, r.weight_drawer, r.weight_sash,
                            r.weight_crank};
  const RandomMechanismKind kinds[] = {RandomMechanismKind::kSideDoor,
                                       RandomMechanismKind::kFlapDoor, RandomMechanismKind::kDrawer,
                                       RandomMechanismKind::kSash, RandomMechanismKind::kCrank};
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

RandomMechanism DrawOnce(PortableRandom& rng, const RandomMechanismRanges& r,
                         const Placement& robot, const KindDraw& kind, std::uint64_t seed) {
  RandomMechanism out;
  out.seed = seed;
  out.kind = kind.kind;
  MechanismSpec& s = out.spec;
  s.name = "random_" + std::to_string(seed);
  const Front front = DrawFront(rng, r, robot);
  s.p_WH = front.F.origin;
  double path_m = 0;
  switch (out.kind) {
    case RandomMechanismKind::kSideDoor:
      path_m = DrawDoor(rng, r.side_door, true, kind.first_variant, front, &out);
      break;
    case RandomMechanismKind::kFlapDoor:
      path_m = DrawDoor(rng, r.flap_door, false, kind.first_variant, front, &out);
      break;
    case RandomMechanismKind::kDrawer:
      path_m = DrawDrawer(rng, r.drawer, true, front, &out);
      break;
    case RandomMechanismKind::kSash:
      path_m = DrawDrawer(rng, r.sash, false, front, &out);
      break;
    case RandomMechanismKind::kCrank:
      path_m = DrawCrank(rng, r.crank, kind.first_variant, r.handle_bar_radius_m, front, &out);
      break;
  }
  if (out.kind != RandomMechanismKind::kCrank) {
    // A bar centred on the handle point: vertical on a side door, horizontal on the rest.
    const Vec3 p_MH = out.X_WM.inverse() * s.p_WH;
    const bool vertical = out.kind == RandomMechanismKind::kSideDoor;
    s.handle_shape =
        HandleBar(r.handle_bar_radius_m, front.bar_length, vertical ? AlongZ() : AlongY(), p_MH);
  }
  DrawTask(rng, r, path_m, &out);
  return out;
}

}  // namespace ajar::scenario::internal
