#pragma once
// The ranges a random mechanism is drawn from (random_mechanism.h), and the checks a draw must pass.
// They are read from a YAML file shaped like these structs: the shipped one is
// worlds/random_mechanisms.yaml (<data dir>/random_mechanisms.yaml once installed), and
// worlds/README.md, "Random mechanisms", documents every field. A file is checked once, when it is
// read (ConfigError naming file, line and field); ranges made in code where they enter
// DrawRandomMechanism. Both are RandomMechanismRanges::Validate().
#include <string>
#include <vector>

#include "ajar/controller/config_error.h"

namespace ajar::scenario {

/// A closed interval a value is drawn from, uniformly; `[min, max]` in a file. min == max fixes
/// the value.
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

/// Everything a random mechanism is drawn from, and the checks a draw must pass. In a file the
/// flat fields come in sections: `kinds` (the weights and the two hinge probabilities),
/// `placement`, then `side_door`, `flap_door`, `drawer`, `sash`, `crank`, then `task`
/// (initial_direction_max_error_deg, the time limit) and `checks` (the rest).
struct RandomMechanismRanges {
  /// Every field inside its valid interval (RandomMechanismRangesFields; a range with min <= max),
  /// then the checks across fields (a kind with a weight, door handles proud of their hinge, a
  /// time limit). The problem's field is named as in a file ("side_door.mass_kg").
  ConfigCheck Validate() const;

  // Relative weights of the kinds (need not sum to 1; at least one > 0).
  double weight_side_door = 0;        ///< vertical hinge, on the left or right
  double weight_flap_door = 0;  ///< horizontal hinge: below (drop-down) or above (lift-up flap)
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

/// Reads and checks a ranges file. Throws ConfigError naming the file, line and field of the
/// first bad value (a missing or unknown field, a range that is not [min, max] with min <= max, a
/// value out of its valid interval, no kind with a weight, ...).
RandomMechanismRanges LoadRandomMechanismRanges(const std::string& path);

/// The shipped ranges file: <config::DataDir()>/random_mechanisms.yaml.
std::string ShippedRandomMechanismRangesPath();

/// The shipped ranges, read from ShippedRandomMechanismRangesPath() at the first call and kept.
/// Throws ConfigError if that file cannot be read (and again at the next call).
const RandomMechanismRanges& ShippedRandomMechanismRanges();

/// One field of a ranges file as the check sees it (for its documentation and the test that keeps
/// worlds/README.md true to it).
struct RangesField {
  enum class Kind { kNumber, kRange, kInteger };
  std::string section;  ///< "kinds", "placement", "side_door", ...
  std::string key;      ///< "weight_side_door", ...
  Kind kind = Kind::kNumber;
  double min = 0;  ///< the valid interval: a number or an integer in [min, max]; a range within it
  double max = 0;
};

/// Every field of a ranges file, in the shipped file's order.
std::vector<RangesField> RandomMechanismRangesFields();

}  // namespace ajar::scenario
