// Random mechanisms (random_mechanism.h): the draw loop. The draw is in draw.cpp, its checks in
// checks.cpp, --describe in describe.cpp, the ranges file in random_mechanism_ranges.cpp.
#include "ajar/scenario/random_mechanism.h"

#include <limits>

#include "ajar/controller/config_error.h"
#include "ajar/geometry/kinematic_chain.h"
#include "ajar/robot/robot_model.h"
#include "checks.h"
#include "draw.h"

namespace ajar::scenario {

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

RandomMechanism DrawRandomMechanism(std::uint64_t seed, const RandomMechanismRanges& ranges,
                                    const config::WorldSpec& world) {
  ThrowIfInvalid("random mechanism ranges", ranges.Validate());
  const internal::Placement robot = internal::RobotPlacement(world);
  const geometry::KinematicChain chain = robot::LoadRobotChain(world.robot);
  const double force_limit_N = world.params.force_limit.limit_N;

  PortableRandom rng(seed);
  const internal::KindDraw kind = internal::DrawKind(rng, ranges);
  std::vector<std::string> rejections;
  for (int attempt = 1; attempt <= ranges.max_attempts; ++attempt) {
    RandomMechanism m = internal::DrawOnce(rng, ranges, robot, kind, seed);
    m.attempt = attempt;
    m.force_limit_N = force_limit_N;
    m.required_force_N =
        RequiredHandleForce_N(m.spec, m.mass_kg, m.X_WM.translation(), world.gravity_W);
    const std::string why = internal::RejectionReason(m, ranges, world, robot, chain);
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

config::WorldSpec RandomMechanismWorld(const config::WorldSpec& world,
                                       const RandomMechanism& drawn) {
  config::WorldSpec out = world;
  out.furniture.clear();
  out.mechanisms = {drawn.spec};
  return out;
}

}  // namespace ajar::scenario
