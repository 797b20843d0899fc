#pragma once
// Random unknown mechanisms: `ajar run --random-mechanism SEED` draws one mechanism (its kind, axis
// orientation, handle radius, mass, damping, friction, spring and preload, and its placement in reach
// of the world's robot) from ranges read from a file (random_mechanism_ranges.h; the shipped
// worlds/random_mechanisms.yaml, documented in worlds/README.md, "Random mechanisms"). The same
// seed, ranges and world give the same mechanism on any machine:
//   - the generator is PortableRandom (portable_random.h);
//   - a drawn value is min + (max - min) u, and every drawn direction is found by rejection in a
//     cube with square roots only, so the drawn numbers use correctly rounded IEEE operations and no
//     sin/cos (ajar::scenario is compiled without floating-point contraction, with its own dot and
//     cross products: src/portable_math.h);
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
#include "ajar/scenario/random_mechanism_ranges.h"

namespace ajar::scenario {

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

/// Draws the mechanism of `seed` for `world`'s robot, gravity and force limit. Throws ConfigError
/// for invalid ranges (RandomMechanismRanges::Validate: ranges made in code are checked here, a
/// file's when it is read) and if no draw in ranges.max_attempts passes the checks,
/// geometry::ModelError for an unusable robot model.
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
double GravityOpeningForce(const config::MechanismSpec& spec, double mass_kg,
                           const Eigen::Vector3d& p_WC, const Eigen::Vector3d& gravity_W);

/// The world an episode on a random mechanism runs in: `world`'s gravity, time step, parameters
/// and robot, none of its furniture and mechanisms, and the drawn mechanism as its only one.
config::WorldSpec RandomMechanismWorld(const config::WorldSpec& world,
                                       const RandomMechanism& drawn);

/// The ranges as YAML comment lines ("# ..."), for `--describe`.
std::string DescribeRanges(const RandomMechanismRanges& ranges);
/// The draw in one line, as --describe's first: "side-door, hinge right, handle radius 0.450 m"
/// (the radius for the rotating kinds only).
std::string DescribeInOneLine(const RandomMechanism& drawn);
/// The draw's summary (kind, attempt, rejections, force, guess error) as YAML comment lines, then
/// "mechanisms:" and the mechanism as a list item in the world-file format (worlds/README.md), which
/// a user can paste into a world file.
std::string DescribeMechanism(const RandomMechanism& drawn);

/// A seed from the command line: decimal digits only, at most 2^64 - 1 (config::ParseSeed).
using config::ParseSeed;

}  // namespace ajar::scenario
