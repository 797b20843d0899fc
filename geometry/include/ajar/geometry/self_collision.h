#pragma once
// Which pairs of an arm's links are never checked against each other, and why: the choices
// MoveIt's setup assistant makes, here on the robot's own model, once per robot (the world file's
// reader computes it when it reads the robot; robot::RobotSpec carries it). Every check of the arm
// against itself uses it: the approach planner's states (ArmCollisionChecker), the start state's
// check (DeepestSelfOverlap), Bullet's contacts between the arm's links.
//   adjacent  links that share a joint (i, i + 1): their shapes meet there by construction;
//   default   pairs whose shapes overlap at the zero configuration (clamped into the limits: the
//             links stacked as the URDF builds them) and at each of the robot's own postures (its
//             IK seed and its home): a pair that overlaps at rest but comes apart in a posture the
//             robot uses is checked, and needs the SRDF to be filtered;
//   always    pairs whose shapes overlap in at least kAlwaysShare of kFilterSamples seeded random
//             configurations within the limits: no motion separates them;
//   srdf      pairs the robot's SRDF disables (MoveIt's <disable_collisions link1= link2=
//             reason=/>; robot.srdf in the world file).
// Links are the chain's (KinematicChain::links(): URDF links merged across fixed joints). An SRDF
// pair of two URDF links merged into one chain link, or of a link outside the chain (a mobile
// platform's), filters nothing here; a link the URDF does not have is an error.
// Frames: B the arm's base (the checks place the chain at X_WB = identity: self distances do not
// depend on where the base stands). Units SI.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ajar/geometry/kinematic_chain.h"

namespace ajar::geometry {

enum class SelfPairReason { kAdjacent, kDefault, kAlways, kSrdf };
/// "adjacent", "default", "always", "srdf".
const char* ToString(SelfPairReason reason);

/// Random configurations the "always" pairs are looked for in, and the share of them a pair must
/// overlap in. A pair stops being sampled once it is apart in more than (1 - share) of the
/// samples, so a robot whose pairs all separate costs about 50 samples.
inline constexpr int kFilterSamples = 1000;
inline constexpr double kAlwaysShare = 0.95;

/// One <disable_collisions> of an SRDF, with its line in the file.
struct SrdfDisabledPair {
  std::string link1, link2;
  std::string reason;  ///< the file's reason attribute ("Adjacent", "Never", "User"...); may be ""
  int line = 0;
};

/// The <disable_collisions> elements of the SRDF at `path`, each link checked against the URDF's
/// link names `urdf_links`. Throws ModelError "<path>:<line>: ..." for a file that cannot be read
/// or parsed, an element without link1 or link2, or a link the URDF does not have.
std::vector<SrdfDisabledPair> ReadSrdfDisabledCollisions(const std::string& path,
                                                         const std::vector<std::string>& urdf_links);

/// The link names of the URDF at `path` (for ReadSrdfDisabledCollisions). Throws ModelError.
std::vector<std::string> UrdfLinkNames(const std::string& path);

/// A link pair left out of every self-collision check, with its reason.
struct FilteredPair {
  int link_a = 0, link_b = 0;  ///< chain link indices, link_a < link_b
  SelfPairReason reason = SelfPairReason::kAdjacent;
  std::string detail;  ///< srdf: the file's reason and line ("User, line 7"); else ""
};

class SelfCollisionFilter {
 public:
  /// Adjacent pairs only (a chain whose other pairs are all checked).
  SelfCollisionFilter() = default;
  /// The filter of `chain`: adjacent, default (at zero and at each of `postures`, n x 1 each),
  /// always, then the pairs of `srdf` (a pair filtered for an earlier reason keeps it).
  /// Allocates; deterministic.
  static SelfCollisionFilter Compute(const KinematicChain& chain,
                                     const std::vector<SrdfDisabledPair>& srdf = {},
                                     const std::vector<VectorJ>& postures = {});

  /// Whether the shapes of chain links i and j (any order, i != j) are checked against each
  /// other.
  bool Checked(int i, int j) const;
  /// Every filtered pair with at least one shape on each link, ordered by (link_a, link_b).
  const std::vector<FilteredPair>& filtered() const { return filtered_; }
  /// The checked pairs (link_a < link_b, both with shapes), ordered.
  std::vector<std::pair<int, int>> CheckedPairs(const KinematicChain& chain) const;

 private:
  std::vector<FilteredPair> filtered_;  // adjacent pairs are implied, listed when they have shapes
};

/// Two links of the arm overlapping, and by how much.
struct SelfOverlap {
  int link_a = 0, link_b = 0;
  double depth_m = 0;  ///< > 0
};

/// The deepest overlap between the shapes of a pair `filter` checks, at configuration q (n x 1);
/// none when no checked pair overlaps.
std::optional<SelfOverlap> DeepestSelfOverlap(const KinematicChain& chain,
                                              const SelfCollisionFilter& filter, const VectorJ& q);

/// "links 'a' and 'b' overlap by 12.3 mm": the message of a start state that cannot be used.
std::string Describe(const KinematicChain& chain, const SelfOverlap& overlap);

}  // namespace ajar::geometry
