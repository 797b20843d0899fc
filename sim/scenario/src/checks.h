#pragma once
// The checks a drawn mechanism must pass (worlds/README.md, "Random mechanisms": force, at rest when
// closed, clear of the base, in reach). They use sin/cos (the opening motion, the IK): only a draw
// sitting exactly on a boundary could come out differently on another libm.
#include <string>

#include "ajar/config/world_spec.h"
#include "ajar/geometry/kinematic_chain.h"
#include "ajar/scenario/random_mechanism.h"
#include "draw.h"

namespace ajar::scenario::internal {

// Why the draw `m` (its required_force_N and force_limit_N set) is redrawn, by the first check it
// fails in the documented order; empty if it passes them all.
std::string RejectionReason(const RandomMechanism& m, const RandomMechanismRanges& r,
                            const config::WorldSpec& world, const Placement& robot,
                            const geometry::KinematicChain& chain);

}  // namespace ajar::scenario::internal
