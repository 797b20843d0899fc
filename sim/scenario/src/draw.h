#pragma once
// The draw of a random mechanism before its checks (checks.h): the kind first, then everything else,
// redrawn from the same stream after a rejection. Uses +, -, *, / and sqrt only (portable_math.h).
#include <cstdint>

#include "ajar/config/world_spec.h"
#include "ajar/scenario/portable_random.h"
#include "ajar/scenario/random_mechanism.h"
#include "portable_math.h"

namespace ajar::scenario::internal {

// Where the robot stands: the base origin, up (against gravity) and forward (the base's x axis made
// horizontal), left = up x forward.
struct Placement {
  Vec3 p_WB, up, forward, left;
};

// Throws ConfigError naming the world if the base's x axis is vertical.
Placement RobotPlacement(const config::WorldSpec& world);

// The kind, and its variant: hinge left / below, a crank's vertical axis. Drawn once per seed, so the
// kinds come in the proportions of their weights whatever the checks reject.
struct KindDraw {
  RandomMechanismKind kind = RandomMechanismKind::kSideDoor;
  bool first_variant = false;
};

KindDraw DrawKind(PortableRandom& rng, const RandomMechanismRanges& r);

// One draw of everything but the kind, before any check.
RandomMechanism DrawOnce(PortableRandom& rng, const RandomMechanismRanges& r,
                         const Placement& robot, const KindDraw& kind, std::uint64_t seed);

}  // namespace ajar::scenario::internal
