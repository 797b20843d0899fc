#pragma once
// Random unknown mechanisms: `ajar run --random-mechanism SEED` draws one mechanism (its kind, axis
// orientation, handle radius, mass, damping, friction, spring and preload, and its placement in reach
// of the world's robot) from documented ranges (worlds/README.md, "Random mechanisms"). The same
// seed, ranges and world give the same mechanism on any machine:
//   - the generator is PortableRandom (portable_random.h);
//   - a drawn value is min + (max - min) u, and every drawn direction is found by rejection in a
//     cube with square roots only, so the drawn numbers use correctly rounded IEEE operations and no
//     sin/cos (this file is compiled without floating-point contraction);
//   - the acceptance checks (reach by IK, the body's sweep past the robot base) use sin/cos, so on
//     another libm only a draw that sits exactly on an acceptance boundary could come out
//     differently.
// A draw that fails a check (out of reach, a body sweeping through the robot base, more force than
// the share of the force limit allows) is redrawn from the same generator stream: the seed fixes
// the whole sequence of attempts.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "ajar/config/seed.h"
#include "ajar/config/world_spec.h"
#include "ajar/scenario/portable_random.h"

namespace ajar::scenario {

/// A closed interval a value is drawn from, uniformly. min == max fixes the value.
struct Range {
  double min = 0;
  double max = 0;
};

/// A door on a revolute joint: a panel (box) with the handle near its free edge.
struct DoorRanges {
  Range handle_radius_m;        ///< the handle point's distance from the hinge axis
  /// The panel reaches this far past the handle towards its free edge. The hinge lies on the
  /// panel's front face, the handle `proud` in front of it, so the panel is
  /// sqrt(radius^2 - proud^2) + margin wide.
  Range edge_margin_m;
  Range extent_along_hinge_m;   ///< the panel's length along the hinge (a side door's height)
  double thickness_m = 0;       ///< the panel's thickness
  Range mass_kg;
  Range damping_Nms_per_rad;
  Range friction_Nm;
  Range spring_Nm_per_rad;      ///< towards closed
  Range preload_Nm;             ///< spring torque at the closed position
  Range target_deg;             ///< the task's opening
  double upper_beyond_target_deg = 0;  ///< the hard stop lies this far past the target
};

/// A drawer or sash on a prismatic joint: a box behind the handle.
struct DrawerRanges {
  Range depth_m;   ///< the box's extent along the face normal (a sash: its thickness)
  Range width_m;   ///< horizontal extent across the face
  Range height_m;  ///< vertical extent
  Range mass_kg;
  Range damping_Ns_per_m;
  Range friction_N;
  Range spring_N_per_m;  ///< towards closed
  Range preload_N;       ///< spring force at the closed position
  Range target_m;        ///< the task's opening
  double upper_beyond_target_m = 0;  ///< the hard stop lies this far past the target
};

/// A crank on a continuous joint: an arm (box) from the hub to the handle knob.
struct CrankRanges {
  Range radius_m;  ///< hub axis to the handle point
  double arm_width_m = 0;      ///< the arm's width; it also reaches this far past hub and handle
  double arm_thickness_m = 0;  ///< along the crank's axis
  Range mass_kg;
  Range damping_Nms_per_rad;
  Range friction_Nm;
  Range target_turns;
  double vertical_axis_probability = 0;  ///< else the axis is horizontal, facing the robot
};

/// Everything a random mechanism is drawn from, and the checks a draw must pass. The shipped
/// values are ShippedRandomMechanismRanges(), documented in worlds/README.md.
struct RandomMechanismRanges {
  // Relative weights of the kinds (need not sum to 1; at least one > 0).
  double weight_side_door = 0;        ///< vertical hinge, on the left or right
  double weight_flap_door = 0;        ///< horizontal hinge: below (drop-down) or above (lift-up flap)
  double weight_drawer = 0;           ///< horizontal drawer
  double weight_sash = 0;             ///< vertical drawer or sash, lifted against gravity
  double weight_crank = 0;            ///< continuous revolute (only if the simulator has cranks)
  double left_hinge_probability = 0;  ///< side doors: hinge on the robot's left
  double hinge_below_probability = 0; ///< flap doors: hinge below the handle (drop-down)

  // Placement, in the robot's frame: up is against gravity, forward is the base's x axis made
  // horizontal.
  Range handle_distance_m;      ///< horizontal distance of the handle from the base's vertical axis
  Range handle_height_m;        ///< handle height above the base origin
  double handle_azimuth_max_deg = 0;  ///< the handle lies within this angle of forward
  double front_yaw_max_deg = 0;       ///< the mechanism's front faces the base within this angle
  Range handle_proud_m;         ///< handle point in front of the body's front face
  /// The handle's shape, part of the moving body: a bar (cylinder) of this radius centred on the
  /// handle point, vertical on a side door, horizontal across the front on the rest; on a crank a
  /// knob of this radius from the arm out to the handle point.
  double handle_bar_radius_m = 0;
  Range handle_bar_length_m;

  DoorRanges side_door;
  DoorRanges flap_door;
  DrawerRanges drawer;
  DrawerRanges sash;
  CrankRanges crank;

  /// The task's first direction guess is uniform on the spherical cap of this half-angle around
  /// the true initial tangent.
  double initial_direction_max_error_deg = 0;
  /// time_limit_s = time_limit_base_s + time_limit_per_m_s * (handle path length to the target).
  double time_limit_base_s = 0;
  double time_limit_per_m_s = 0;

  // Checks.
  /// Weight + Coulomb friction + spring (at the upper limit) at the handle, statically, at most
  /// this share of the world's force limit (force_limit.limit_N of its parameter file).
  double max_force_share = 0;
  /// The start grasp (StartGraspTarget, the episode's IK) must be solvable along the handle's path
  /// to the target, and also at the closed and target positions moved this far further from the
  /// base origin.
  double reach_margin_m = 0;
  double reach_path_step_deg = 0;  ///< IK checks along a revolute path, every this many degrees
  double reach_path_step_m = 0;    ///< and along a prismatic one
  /// No point of the moving body comes closer than this to the vertical line through the robot base,
  /// at any opening up to the upper limit (a crank: one turn).
  double base_clearance_m = 0;
  int max_attempts = 0;  ///< draws before giving up (a robot that can reach nothing in the ranges)
};

/// The shipped ranges (worlds/README.md, "Random mechanisms").
RandomMechanismRanges ShippedRandomMechanismRanges();

/// Throws std::invalid_argument naming the first field out of its valid range (min > max, a
/// negative mass, probabilities outside [0, 1], ...).
void ValidateRanges(const RandomMechanismRanges& ranges);

enum class RandomMechanismKind { kSideDoor, kFlapDoor, kDrawer, kSash, kCrank };
const char* ToString(RandomMechanismKind kind);  ///< "side-door", "flap-door", ...

/// One drawn mechanism and how it was drawn.
struct RandomMechanism {
  std::uint64_t seed = 0;
  int attempt = 0;  ///< 1-based index of the accepted draw
  std::vector<std::string> rejections;  ///< why each earlier attempt was redrawn
  RandomMechanismKind kind = RandomMechanismKind::kSideDoor;
  std::string variant;  ///< "hinge left", "hinge below (drop-down)", "vertical axis", ...
  config::MechanismSpec spec;   ///< named "random_<seed>"
  // The moving body, one solid box (also in spec, in the form config.h holds it).
  Eigen::Vector3d body_size_m = Eigen::Vector3d::Zero();
  Eigen::Isometry3d X_WM = Eigen::Isometry3d::Identity();  ///< box pose, closed
  double mass_kg = 0;
  double handle_radius_m = 0;  ///< rotating kinds: handle distance from the axis; else 0
  Eigen::Vector3d initial_tangent_W = Eigen::Vector3d::Zero();  ///< true tangent at closed
  double initial_direction_error_deg = 0;  ///< angle of the guess from initial_tangent_W
  double required_force_N = 0;  ///< RequiredHandleForce_N of the spec
  double force_limit_N = 0;     ///< the world's
};

/// Draws the mechanism of `seed` for `world`'s robot, gravity and force limit. Throws
/// std::invalid_argument for invalid ranges, ConfigError (world_file.h) if no draw in
/// ranges.max_attempts passes the checks, geometry::ModelError for an unusable robot model.
RandomMechanism DrawRandomMechanism(std::uint64_t seed, const RandomMechanismRanges& ranges,
                                    const config::WorldSpec& world);

/// The static force the robot must apply at the handle, along its path, to move the mechanism at
/// its worst point up to the upper limit (a crank: its target), bounded from above: (|weight
/// component resisting or driving the motion| + Coulomb friction + preload + stiffness * upper),
/// for rotating joints divided by the handle's distance from the axis. The weight acts at p_WC,
/// the centre of mass; for rotation it is bounded by m |g_perp| (distance of C from the axis).
double RequiredHandleForce_N(const config::MechanismSpec& spec, double mass_kg,
                             const Eigen::Vector3d& p_WC, const Eigen::Vector3d& gravity_W);

/// The weight's generalized force on the joint in the opening direction at the closed state: N m
/// about the axis (revolute, continuous) or N along it (prismatic), positive if gravity opens it. A
/// draw is accepted only if it rests when closed: this minus the preload is at most the friction,
/// and, for a joint without a stop at 0 (a crank), at least minus the friction.
double GravityOpeningForce(const config::MechanismSpec& spec, double mass_kg, const Eigen::Vector3d& p_WC,
                           const Eigen::Vector3d& gravity_W);

/// The world an episode on a random mechanism runs in: `world`'s gravity, time step, parameters
/// and robot, none of its furniture and mechanisms, and the drawn mechanism as its only one.
config::WorldSpec RandomMechanismWorld(const config::WorldSpec& world, const RandomMechanism& drawn);

/// The ranges as YAML comment lines ("# ..."), for `--describe`.
std::string DescribeRanges(const RandomMechanismRanges& ranges);
/// The draw's summary (kind, attempt, rejections, force, guess error) as YAML comment lines, then
/// "mechanisms:" and the mechanism as a list item in the world-file format (worlds/README.md), which
/// a user can paste into a world file.
std::string DescribeMechanism(const RandomMechanism& drawn);

/// A seed from the command line: decimal digits only, at most 2^64 - 1 (config::ParseSeed).
using config::ParseSeed;

}  // namespace ajar::scenario
