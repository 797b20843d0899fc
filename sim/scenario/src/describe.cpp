// --describe (random_mechanism.h): the ranges and the drawn mechanism as YAML, in the world-file
// format a user can paste (worlds/README.md).
#include <algorithm>
#include <cmath>

#include "ajar/scenario/random_mechanism.h"
#include "portable_math.h"
#include "text.h"

namespace ajar::scenario {
namespace {

using config::MechanismSpec;
using internal::kDeg;
using internal::kTwoPi;
using internal::Num;
using internal::RangeText;
using internal::Vec;
using internal::Vec3;

std::string DoorText(const DoorRanges& d, const std::string& name) {
  return "#   " + name + ": handle_radius_m " + RangeText(d.handle_radius_m) + ", edge_margin_m " +
         RangeText(d.edge_margin_m) + ", extent_along_hinge_m " +
         RangeText(d.extent_along_hinge_m) + ", thickness_m " + Num(d.thickness_m) +
         "\n#     mass_kg " + RangeText(d.mass_kg) + ", damping_Nms_per_rad " +
         RangeText(d.damping_Nms_per_rad) + ", friction_Nm " + RangeText(d.friction_Nm) +
         ", spring_Nm_per_rad " + RangeText(d.spring_Nm_per_rad) + ", preload_Nm " +
         RangeText(d.preload_Nm) + "\n#     target_deg " + RangeText(d.target_deg) +
         ", upper_beyond_target_deg " + Num(d.upper_beyond_target_deg) + "\n";
}

std::string DrawerText(const DrawerRanges& d, const std::string& name) {
  return "#   " + name + ": depth_m " + RangeText(d.depth_m) + ", width_m " + RangeText(d.width_m) +
         ", height_m " + RangeText(d.height_m) + "\n#     mass_kg " + RangeText(d.mass_kg) +
         ", damping_Ns_per_m " + RangeText(d.damping_Ns_per_m) + ", friction_N " +
         RangeText(d.friction_N) + ", spring_N_per_m " + RangeText(d.spring_N_per_m) +
         ", preload_N " + RangeText(d.preload_N) + "\n#     target_m " + RangeText(d.target_m) +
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

std::string PoseText(const Eigen::Isometry3d& X) {
  return "{xyz_m: " + Vec(X.translation()) + ", rpy_deg: " + Vec(RpyDeg(X.linear())) + "}";
}

// The draw's summary and its redrawn attempts, as comment lines.
std::string SummaryText(const RandomMechanism& m) {
  std::string t;
  t += "# Seed " + std::to_string(m.seed) + ": " + DescribeInOneLine(m);
  t += "\n#   drawn at attempt " + std::to_string(m.attempt) +
       "; static handle force needed at most " + internal::Format("%.1f", m.required_force_N) +
       " N of the " + Num(m.force_limit_N) + " N limit; first guess " +
       internal::Format("%.1f", m.initial_direction_error_deg) + " deg off the true tangent " +
       Vec(m.initial_tangent_W) + "\n";
  for (std::size_t i = 0; i < m.rejections.size(); ++i)
    t += "#   attempt " + std::to_string(i + 1) + " redrawn: " + m.rejections[i] + "\n";
  return t;
}

// The joint's dynamics, limits and task, in the units of its type.
std::string JointText(const MechanismSpec& s) {
  std::string t;
  if (s.type == MechanismSpec::Type::kPrismatic) {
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
    if (s.type == MechanismSpec::Type::kContinuous) {
      t += "    task: {target_turns: " + Num(s.target / kTwoPi);
    } else {
      t += "    lower_deg: " + Num(s.lower / kDeg) + "\n";
      t += "    upper_deg: " + Num(s.upper / kDeg) + "\n";
      t += "    task: {target_deg: " + Num(s.target / kDeg);
    }
  }
  t += ", time_limit_s: " + Num(s.time_limit_s) +
       ", initial_direction: " + Vec(s.initial_direction_W) + "}\n";
  return t;
}

}  // namespace

std::string DescribeInOneLine(const RandomMechanism& m) {
  std::string t = std::string(ToString(m.kind)) + ", " + m.variant;
  if (m.handle_radius_m > 0)
    t += ", handle radius " + internal::Format("%.3f", m.handle_radius_m) + " m";
  return t;
}

std::string DescribeRanges(const RandomMechanismRanges& r) {
  std::string t;
  t += "# Random mechanism ranges (uniform on [min, max]; worlds/README.md, \"Random "
       "mechanisms\"):\n";
  t += "#   kind weights: side_door " + Num(r.weight_side_door) + ", flap_door " +
       Num(r.weight_flap_door) + ", drawer " + Num(r.weight_drawer) + ", sash " +
       Num(r.weight_sash) + ", crank " + Num(r.weight_crank) + "; left_hinge_probability " +
       Num(r.left_hinge_probability) + ", hinge_below_probability " +
       Num(r.hinge_below_probability) + "\n";
  t += "#   placement: handle_distance_m " + RangeText(r.handle_distance_m) + ", handle_height_m " +
       RangeText(r.handle_height_m) + ", handle_azimuth_max_deg " + Num(r.handle_azimuth_max_deg) +
       ", front_yaw_max_deg " + Num(r.front_yaw_max_deg) + ", handle_proud_m " +
       RangeText(r.handle_proud_m) + ", handle_bar_radius_m " + Num(r.handle_bar_radius_m) +
       ", handle_bar_length_m " + RangeText(r.handle_bar_length_m) + "\n";
  t += DoorText(r.side_door, "side_door");
  t += DoorText(r.flap_door, "flap_door");
  t += DrawerText(r.drawer, "drawer");
  t += DrawerText(r.sash, "sash");
  t += "#   crank: radius_m " + RangeText(r.crank.radius_m) + ", arm_width_m " +
       Num(r.crank.arm_width_m) + ", arm_thickness_m " + Num(r.crank.arm_thickness_m) +
       ", mass_kg " + RangeText(r.crank.mass_kg) + "\n#     damping_Nms_per_rad " +
       RangeText(r.crank.damping_Nms_per_rad) + ", friction_Nm " + RangeText(r.crank.friction_Nm) +
       ", target_turns " + RangeText(r.crank.target_turns) + ", vertical_axis_probability " +
       Num(r.crank.vertical_axis_probability) + "\n";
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
  std::string t = SummaryText(m);
  t += "mechanisms:\n";
  t += "  - name: " + s.name + "\n";
  t += std::string("    type: ") +
       (prismatic ? "prismatic"
        : crank   ? "continuous"
                  : "revolute") +
       "\n";
  t += "    axis: " + Vec(s.axis_W) + "\n";
  if (!prismatic) t += "    axis_point_m: " + Vec(s.p_WA) + "\n";
  t += "    handle:\n";
  t += "      point_m: " + Vec(s.p_WH) + "\n";
  if (s.handle_shape)
    t += "      shape: {radius_m: " + Num(s.handle_shape->radius_m) +
         ", length_m: " + Num(s.handle_shape->length_m) +
         ", pose: " + PoseText(m.X_WM * s.handle_shape->X_LS) + "}\n";
  t += "    body: {size_m: " + Vec(m.body_size_m) + ", pose: " + PoseText(m.X_WM) + "}\n";
  t += "    mass_kg: " + Num(m.mass_kg) + "\n";
  t += JointText(s);
  return t;
}

}  // namespace ajar::scenario
