// ArmCollisionChecker on FCL 0.7's GJK, called directly on shapes built once (as base_zone.cpp
// does): fcl::distance() on collision objects would allocate per query.
#include "ajar/geometry/arm_collision_checker.h"

#include <fcl/narrowphase/detail/gjk_solver_indep.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <variant>

#include "fcl_shapes.h"
#include "shape_bounds.h"

namespace ajar::geometry {
namespace {

using internal::FclShape;

FclShape MakeFclShape(const CollisionShape& shape) {
  return internal::MakeFclShape(shape, "ArmCollisionChecker");
}

using internal::PairDistance;

// What the motion bound keeps in hand, m: FCL's GJK stops within 1e-6 of the distance (relative),
// so a distance it returns may exceed the true one by that much; this is a hundred times more.
constexpr double kMotionSlack_m = 1e-4;

// How close two distances (a pair's, a box's) must come, m, to count as equal but for rounding:
// GJK's witness points and the boxes are within some 1e-15 m of the shapes here.
constexpr double kTieBand_m = 1e-12;

// Folds a pair's reach into its row's minimum when the pair's turn ends (whichever way it ends).
class RowMinimum {
 public:
  RowMinimum(double* row_m, const double* reach_m) : row_m_(row_m), reach_m_(reach_m) {}
  ~RowMinimum() { *row_m_ = std::min(*row_m_, *reach_m_); }
  RowMinimum(const RowMinimum&) = delete;
  RowMinimum& operator=(const RowMinimum&) = delete;

 private:
  double* row_m_;
  const double* reach_m_;
};

struct ArmShape {
  int link_index = 0;
  CollisionShape shape;  // its X_LS places it in the link frame
  FclShape fcl_shape;
  double radius_m = 0;   // BoundingRadius(shape), about its frame's origin
};

struct WorldEntry {
  int object_index = -1;
  FclShape fcl_shape;
  Eigen::Isometry3d X_WS;
  Eigen::AlignedBox3d box_W;
  int first_link = 0;  // checked against the shapes of links from this one on
};

}  // namespace

int SegmentSteps(double distance_rad, double resolution_rad) {
  return std::max(1, static_cast<int>(std::ceil(distance_rad / resolution_rad)));
}

VectorJ SegmentState(const VectorJ& q_a, const VectorJ& q_b, int k, int steps) {
  return q_a + (static_cast<double>(k) / steps) * (q_b - q_a);
}

double BoundingRadius(const CollisionShape& shape) {
  switch (shape.kind) {
    case CollisionShape::Kind::kBox:
      return shape.box_size_m.norm() / 2;
    case CollisionShape::Kind::kCylinder:
      return std::hypot(shape.radius_m, shape.length_m / 2);
    case CollisionShape::Kind::kSphere:
      return shape.radius_m;
    case CollisionShape::Kind::kConvex: {
      double radius_m = 0;
      if (shape.hull)
        for (const Eigen::Vector3d& v : shape.hull->vertices)
          radius_m = std::max(radius_m, v.norm());
      return radius_m;
    }
  }
  return 0;
}

VectorJ ShapeMotionLevers(const KinematicChain& chain, int link_index,
                          const CollisionShape& shape) {
  return BallMotionLevers(chain, link_index, shape.X_LS.translation(), BoundingRadius(shape));
}

VectorJ BallMotionLevers(const KinematicChain& chain, int link_index,
                         const Eigen::Vector3d& p_LS, double radius_m) {
  const int n = chain.num_joints();
  if (link_index < 0 || link_index > n)
    throw std::invalid_argument("motion levers: no link " + std::to_string(link_index) +
                                " in a chain of " + std::to_string(n) + " joints");
  VectorJ levers = VectorJ::Zero(n);
  // A bound on the distance from joint j's origin to any point of the ball, walked from the
  // ball's link back to the base: link j + 1's origin is joint j's (moved along the axis by up to
  // the joint's range if it is prismatic), and joint j's origin lies |X_PJ| from link j's.
  double reach_m = p_LS.norm() + radius_m;
  for (int j = link_index - 1; j >= 0; --j) {
    const ChainJoint& joint = chain.joints()[static_cast<std::size_t>(j)];
    if (joint.type == JointType::kPrismatic) {
      levers[j] = 1;
      reach_m += std::max(std::abs(joint.lower), std::abs(joint.upper));
    } else {
      levers[j] = reach_m;
    }
    reach_m += joint.X_PJ.translation().norm();
  }
  return levers;
}

VectorJ SegmentMotionLevers(const KinematicChain& chain, const KinematicsData& at_q_a,
                            int link_index, const Eigen::Vector3d& p_LS, double radius_m,
                            const VectorJ& levers, const VectorJ& dq_abs) {
  VectorJ out = levers;
  const Eigen::Vector3d c_W = at_q_a.X_WL[static_cast<std::size_t>(link_index)] * p_LS;
  // How far the shape's centre can move, over the segment, by the joints after j: moving joint i
  // turns (or slides) it by at most out[i] per unit, and nothing else moves it against joint j's
  // axis (the joints before j carry both along; joint j turns it about its own axis).
  double downstream_m = 0;
  for (int j = link_index - 1; j >= 0; --j) {
    const auto k = static_cast<std::size_t>(j);
    if (chain.joints()[k].type == JointType::kRevolute) {
      const double axis_distance_m = at_q_a.a_WJ[k].cross(c_W - at_q_a.p_WJ[k]).norm();
      out[j] = std::min(levers[j], axis_distance_m + radius_m + downstream_m);
    }
    downstream_m += out[j] * dq_abs[j];
  }
  return out;
}

struct ArmCollisionChecker::Impl {
  const KinematicChain* chain = nullptr;
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  bool aabb_prefilter = true;
  std::vector<ArmShape> arm;
  std::vector<WorldEntry> world;
  int num_objects = 0;
  std::vector<std::pair<int, int>> self_pairs;        // link pairs
  std::vector<std::pair<int, int>> self_shape_pairs;  // arm shape index pairs of those links
  fcl::detail::GJKSolver_indep<double> gjk;

  std::vector<VectorJ> levers;  // per arm shape: ShapeMotionLevers
  std::vector<VectorJ> segment_levers;  // per arm shape: SegmentMotionLevers of the segment

  // Workspace of one check.
  KinematicsData data;
  std::vector<Eigen::Isometry3d> X_WS;    // per arm shape
  std::vector<Eigen::AlignedBox3d> box_W;  // per arm shape
  std::uint64_t links_placed = 0;          // PlaceLinks calls so far
  std::vector<std::uint64_t> shape_placed;  // per arm shape: links_placed when it was placed

  // Workspace of one CheckSegment: consecutive states are close, so a pair's distance at one
  // state bounds it from below at the next ones, less how far the shapes can have moved. Each
  // pair keeps reach = (a lower bound on its distance at some state k) + k * step_m (its shapes'
  // largest relative motion from one state to the next): at state k' its distance is at least
  // reach - k' * step_m. Per arm shape x world shape (world) and per self shape pair (self).
  std::vector<double> world_step_m, self_step_m;  // per arm shape, per self shape pair
  std::vector<double> world_reach_m, self_reach_m;
  // Per arm shape, the smallest reach of its world pairs: while even that one's bound passes, the
  // shape's whole row is passed without looking at its pairs.
  std::vector<double> row_reach_m;

  Impl(const KinematicChain& c, const Eigen::Isometry3d& X_WB_in) : chain(&c), X_WB(X_WB_in), data(c) {}

  // The world's shapes and the workspace sized for them and the arm's shapes (arm set).
  void SetWorld(const CollisionWorld& w) {
    for (int i = 0; i < w.num_shapes(); ++i) {
      const WorldShape& shape = w.shape(i);
      world.push_back({shape.object_index, MakeFclShape(shape.shape), shape.X_WS,
                       internal::BoundingBox(shape.shape, shape.X_WS)});
    }
    num_objects = w.num_objects();
    X_WS.resize(arm.size());
    box_W.resize(arm.size());
    segment_levers.resize(arm.size());
    shape_placed.assign(arm.size(), 0);
    world_step_m.resize(arm.size());
    world_reach_m.resize(arm.size() * world.size());
    row_reach_m.resize(arm.size());
  }

  // The links at q; each shape's pose and box follow on demand (PlaceShape), as a segment's
  // states mostly need a few of them.
  void PlaceLinks(const VectorJ& q) {
    ForwardKinematics(*chain, X_WB, q, &data);
    ++links_placed;
  }
  void PlaceShape(std::size_t s) {
    if (shape_placed[s] == links_placed) return;
    X_WS[s] = data.X_WL[static_cast<std::size_t>(arm[s].link_index)] * arm[s].shape.X_LS;
    box_W[s] = internal::BoundingBox(arm[s].shape, X_WS[s]);
    shape_placed[s] = links_placed;
  }
  void Place(const VectorJ& q) {
    PlaceLinks(q);
    for (std::size_t s = 0; s < arm.size(); ++s) PlaceShape(s);
  }

  // Whether pair (a, b) is within `margin` (prefiltered by their boxes).
  bool WorldPairTooClose(std::size_t s, const WorldEntry& w, double margin) const {
    if (aabb_prefilter && internal::BoxDistance(box_W[s], w.box_W) > margin) return false;
    return PairDistance(gjk, arm[s].fcl_shape, X_WS[s], w.fcl_shape, w.X_WS) <= margin;
  }
  bool SelfPairTooClose(std::size_t a, std::size_t b, double margin) const {
    if (aabb_prefilter && internal::BoxDistance(box_W[a], box_W[b]) > margin) return false;
    return PairDistance(gjk, arm[a].fcl_shape, X_WS[a], arm[b].fcl_shape, X_WS[b]) <= margin;
  }

  bool Valid(const ClearanceQuery& query) const {
    for (std::size_t s = 0; s < arm.size(); ++s) {
      for (const WorldEntry& w : world) {
        if (w.object_index == query.ignored_object || arm[s].link_index < w.first_link) continue;
        if (WorldPairTooClose(s, w, query.world_clearance_m)) return false;
      }
    }
    return SelfValid(query.self_clearance_m);
  }

  double SelfDistance(double best) const {
    for (const auto& [a, b] : self_shape_pairs) {
      const auto ia = static_cast<std::size_t>(a), ib = static_cast<std::size_t>(b);
      if (aabb_prefilter && internal::BoxDistance(box_W[ia], box_W[ib]) >= best) continue;
      best = std::min(
          best, PairDistance(gjk, arm[ia].fcl_shape, X_WS[ia], arm[ib].fcl_shape, X_WS[ib]));
    }
    return best;
  }

  // The smallest world distance below `best` at the placed state, else best (pairs whose boxes
  // keep them at least that far are skipped).
  double WorldDistance(const ClearanceQuery& query, double best) const {
    for (std::size_t s = 0; s < arm.size(); ++s) {
      for (const WorldEntry& w : world) {
        if (w.object_index == query.ignored_object || arm[s].link_index < w.first_link) continue;
        if (aabb_prefilter && internal::BoxDistance(box_W[s], w.box_W) >= best) continue;
        best = std::min(best, PairDistance(gjk, arm[s].fcl_shape, X_WS[s], w.fcl_shape, w.X_WS));
      }
    }
    return best;
  }

  bool SelfValid(double margin) const {
    for (const auto& [a, b] : self_shape_pairs) {
      if (SelfPairTooClose(static_cast<std::size_t>(a), static_cast<std::size_t>(b), margin))
        return false;
    }
    return true;
  }

  // The segment being checked with the motion bound. Its states are placed only when some pair
  // needs its box or its distance there.
  struct Segment {
    VectorJ q_a, q_b;
    int steps = 1;
    int placed = -1;  // the state placed now, -1 none
  };
  Segment segment;

  void PlaceState(int k) {
    if (segment.placed == k) return;
    PlaceLinks(SegmentState(segment.q_a, segment.q_b, k, segment.steps));
    segment.placed = k;
  }

  // Sets up the motion bounds of the segment q_a -> q_b in `steps` equal steps.
  void StartSegment(const VectorJ& q_a, const VectorJ& q_b, int steps) {
    segment.q_a = q_a;
    segment.q_b = q_b;
    segment.steps = steps;
    segment.placed = -1;
    const VectorJ dq_abs = (q_b - q_a).cwiseAbs();
    const VectorJ dq_step = dq_abs / steps;
    // The levers of this segment, from its first state (placed here: every walk starts there).
    PlaceState(0);
    for (std::size_t s = 0; s < arm.size(); ++s) {
      segment_levers[s] = SegmentMotionLevers(*chain, data, arm[s].link_index,
                                              arm[s].shape.X_LS.translation(), arm[s].radius_m,
                                              levers[s], dq_abs);
      world_step_m[s] = segment_levers[s].dot(dq_step);
    }
    // Relative motion of a self pair: only the joints between its two links move one against the
    // other (links i < j: joints i .. j - 1).
    for (std::size_t p = 0; p < self_shape_pairs.size(); ++p) {
      const auto a = static_cast<std::size_t>(self_shape_pairs[p].first);
      const auto b = static_cast<std::size_t>(self_shape_pairs[p].second);
      const int first = arm[a].link_index, count = arm[b].link_index - arm[a].link_index;
      self_step_m[p] =
          segment_levers[b].segment(first, count).dot(dq_step.segment(first, count));
    }
    ForgetBounds();
  }

  // The bounds hold for the states after the one each was found at, so a walk that starts over
  // starts without them.
  void ForgetBounds() {
    std::fill(world_reach_m.begin(), world_reach_m.end(), -std::numeric_limits<double>::infinity());
    std::fill(row_reach_m.begin(), row_reach_m.end(), -std::numeric_limits<double>::infinity());
    std::fill(self_reach_m.begin(), self_reach_m.end(), -std::numeric_limits<double>::infinity());
  }

  // WorldDistance at state k of the segment, with the motion bound: a pair whose bound, less
  // kMotionSlack_m, is at least `best` is not solved (its distance could not lower best). If
  // second_m is given, it keeps the smallest of the distances solved other than the one best
  // ends at, and of the box distances of the pairs the boxes skipped: how near a runner-up
  // comes to the minimum.
  double WorldDistanceAt(const ClearanceQuery& query, int k, double best, double* second_m) {
    const std::size_t num_world = world.size();
    for (std::size_t s = 0; s < arm.size(); ++s) {
      const double travel_m = k * world_step_m[s];
      if (row_reach_m[s] - travel_m - kMotionSlack_m >= best) continue;
      double row_m = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < num_world; ++i) {
        const WorldEntry& w = world[i];
        if (w.object_index == query.ignored_object || arm[s].link_index < w.first_link) continue;
        double& reach_m = world_reach_m[s * num_world + i];
        RowMinimum row(&row_m, &reach_m);
        if (reach_m - travel_m - kMotionSlack_m >= best) continue;
        PlaceState(k);
        PlaceShape(s);
        const double box_m = internal::BoxDistance(box_W[s], w.box_W);
        if (box_m >= best) {
          reach_m = std::max(reach_m, box_m + travel_m);
          if (second_m) *second_m = std::min(*second_m, box_m);
          continue;
        }
        const double d_m = PairDistance(gjk, arm[s].fcl_shape, X_WS[s], w.fcl_shape, w.X_WS);
        reach_m = d_m + travel_m;
        if (second_m) *second_m = std::min(*second_m, std::max(best, d_m));
        best = std::min(best, d_m);
      }
      row_reach_m[s] = row_m;
    }
    return best;
  }

  // Whether every world pair is farther apart than the clearance at state k, with the motion
  // bound. Sets *tie if a pair whose box is beyond the clearance came out within it (rounding, at
  // the clearance): whether a single walk solves that pair depends on its running minimum.
  bool WorldValidAt(const ClearanceQuery& query, int k, bool* tie) {
    const double clearance_m = query.world_clearance_m;
    const std::size_t num_world = world.size();
    for (std::size_t s = 0; s < arm.size(); ++s) {
      const double travel_m = k * world_step_m[s];
      if (row_reach_m[s] - travel_m - kMotionSlack_m > clearance_m) continue;
      double row_m = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < num_world; ++i) {
        const WorldEntry& w = world[i];
        if (w.object_index == query.ignored_object || arm[s].link_index < w.first_link) continue;
        double& reach_m = world_reach_m[s * num_world + i];
        RowMinimum row(&row_m, &reach_m);
        if (reach_m - travel_m - kMotionSlack_m > clearance_m) continue;
        PlaceState(k);
        PlaceShape(s);
        const double box_m = internal::BoxDistance(box_W[s], w.box_W);
        if (box_m > clearance_m + kTieBand_m) {
          reach_m = std::max(reach_m, box_m + travel_m);
          continue;
        }
        const double d_m = PairDistance(gjk, arm[s].fcl_shape, X_WS[s], w.fcl_shape, w.X_WS);
        reach_m = d_m + travel_m;
        if (d_m <= clearance_m) {
          *tie = box_m > clearance_m;
          row_reach_m[s] = -std::numeric_limits<double>::infinity();  // the row was cut short
          return false;
        }
      }
      row_reach_m[s] = row_m;
    }
    return true;
  }

  // SelfValid at state k of the segment, with the motion bound.
  bool SelfValidAt(double margin, int k) {
    for (std::size_t p = 0; p < self_shape_pairs.size(); ++p) {
      const auto a = static_cast<std::size_t>(self_shape_pairs[p].first);
      const auto b = static_cast<std::size_t>(self_shape_pairs[p].second);
      const double travel_m = k * self_step_m[p];
      double& reach_m = self_reach_m[p];
      if (reach_m - travel_m - kMotionSlack_m > margin) continue;
      PlaceState(k);
      PlaceShape(a);
      PlaceShape(b);
      const double box_m = internal::BoxDistance(box_W[a], box_W[b]);
      if (box_m > margin) {
        reach_m = std::max(reach_m, box_m + travel_m);
        continue;
      }
      const double d_m = PairDistance(gjk, arm[a].fcl_shape, X_WS[a], arm[b].fcl_shape, X_WS[b]);
      reach_m = d_m + travel_m;
      if (d_m <= margin) return false;
    }
    return true;
  }

  // The single walk of the definition (states in order, the running minimum as the world pairs'
  // bound), with the motion bound.
  SegmentCheck CheckSegmentInOrder(const VectorJ& q_a, const VectorJ& q_b, int steps,
                                   const ClearanceQuery& query) {
    StartSegment(q_a, q_b, steps);
    SegmentCheck check;
    check.min_world_distance_m = std::numeric_limits<double>::infinity();
    for (int k = 0; k <= steps; ++k) {
      ++check.states_checked;
      check.min_world_distance_m = WorldDistanceAt(query, k, check.min_world_distance_m, nullptr);
      if (!(check.min_world_distance_m > query.world_clearance_m) ||
          !SelfValidAt(query.self_clearance_m, k))
        return check;  // valid stays false
    }
    check.valid = true;
    return check;
  }

  // The same answer in two walks. The first finds the first state that is not valid (the world
  // pairs against the clearance, not against a running minimum). The second finds the smallest
  // world distance over the checked states, starting from the last one: a path's distance mostly
  // falls towards its end (the pre-grasp, the grasp), where the single walk solves the nearest
  // pair at every state to follow its minimum down. The minimum over the same distances is the
  // same whatever the order, but a pair whose boxes' gap is its shapes' (an upright link before
  // a cupboard's front) can come out below its box distance by rounding, and whether a walk
  // solves or skips it then depends on its running minimum. That matters only where two
  // candidates tie to rounding, at the clearance or at the minimum (a runner-up within
  // kTieBand_m of it); there the answer is the single walk's.
  SegmentCheck CheckSegmentWithBounds(const VectorJ& q_a, const VectorJ& q_b, int steps,
                                      const ClearanceQuery& query) {
    StartSegment(q_a, q_b, steps);
    SegmentCheck check;
    check.valid = true;
    int last = steps;
    bool tie = false;
    for (int k = 0; k <= steps; ++k) {
      if (!WorldValidAt(query, k, &tie) || !SelfValidAt(query.self_clearance_m, k)) {
        check.valid = false;
        last = k;
        break;
      }
    }
    if (tie) return CheckSegmentInOrder(q_a, q_b, steps, query);
    check.states_checked = last + 1;
    ForgetBounds();
    double second_m = std::numeric_limits<double>::infinity();
    double best = WorldDistanceAt(query, last, std::numeric_limits<double>::infinity(), &second_m);
    ForgetBounds();
    for (int k = 0; k < last; ++k) best = WorldDistanceAt(query, k, best, &second_m);
    if (second_m <= best + kTieBand_m) return CheckSegmentInOrder(q_a, q_b, steps, query);
    check.min_world_distance_m = best;
    return check;
  }
};

ArmCollisionChecker::ArmCollisionChecker(const KinematicChain& chain,
                                         const Eigen::Isometry3d& X_WB,
                                         const CollisionWorld& world, double self_clearance_m,
                                         bool aabb_prefilter)
    : ArmCollisionChecker(chain, X_WB, world, self_clearance_m, SelfCollisionFilter(),
                          aabb_prefilter) {}

ArmCollisionChecker::ArmCollisionChecker(const KinematicChain& chain,
                                         const Eigen::Isometry3d& X_WB,
                                         const CollisionWorld& world, double self_clearance_m,
                                         const SelfCollisionFilter& filter, bool aabb_prefilter)
    : impl_(std::make_unique<Impl>(chain, X_WB)) {
  if (!(std::isfinite(self_clearance_m) && self_clearance_m >= 0))
    throw std::invalid_argument(
        "ArmCollisionChecker: self_clearance_m must be >= 0 and finite, got " +
        std::to_string(self_clearance_m));
  Impl& m = *impl_;
  m.aabb_prefilter = aabb_prefilter;
  for (int i = 0; i < static_cast<int>(chain.links().size()); ++i) {
    for (const CollisionShape& shape : chain.links()[static_cast<std::size_t>(i)].collisions)
      m.arm.push_back({i, shape, MakeFclShape(shape), BoundingRadius(shape)});
  }
  for (const ArmShape& shape : m.arm)
    m.levers.push_back(ShapeMotionLevers(chain, shape.link_index, shape.shape));
  m.SetWorld(world);

  // Self pairs: links two or more apart that the filter checks, unless the reference posture
  // already joins them.
  const JointLimits limits = chain.limits();
  const VectorJ q_reference =
      VectorJ::Zero(chain.num_joints()).cwiseMax(limits.lower).cwiseMin(limits.upper);
  m.Place(q_reference);
  const int num_links = static_cast<int>(chain.links().size());
  for (int i = 0; i < num_links; ++i) {
    for (int j = i + 2; j < num_links; ++j) {
      if (!filter.Checked(i, j)) continue;
      std::vector<std::pair<int, int>> shape_pairs;
      bool joined = false;
      for (std::size_t a = 0; a < m.arm.size(); ++a) {
        for (std::size_t b = 0; b < m.arm.size(); ++b) {
          if (m.arm[a].link_index != i || m.arm[b].link_index != j) continue;
          shape_pairs.emplace_back(static_cast<int>(a), static_cast<int>(b));
          joined = joined || PairDistance(m.gjk, m.arm[a].fcl_shape, m.X_WS[a], m.arm[b].fcl_shape,
                                          m.X_WS[b]) <= self_clearance_m;
        }
      }
      if (shape_pairs.empty() || joined) continue;
      m.self_pairs.emplace_back(i, j);
      m.self_shape_pairs.insert(m.self_shape_pairs.end(), shape_pairs.begin(), shape_pairs.end());
    }
  }
  m.self_step_m.resize(m.self_shape_pairs.size());
  m.self_reach_m.resize(m.self_shape_pairs.size());
}

ArmCollisionChecker::ArmCollisionChecker(const ArmCollisionChecker& same_arm,
                                         const Eigen::Isometry3d& X_WB,
                                         const CollisionWorld& world)
    : impl_(std::make_unique<Impl>(*same_arm.impl_->chain, X_WB)) {
  Impl& m = *impl_;
  const Impl& other = *same_arm.impl_;
  m.aabb_prefilter = other.aabb_prefilter;
  m.arm = std::vector<ArmShape>(other.arm);  // (a hull shape copies, but does not assign)
  m.levers = other.levers;
  m.SetWorld(world);
  m.self_pairs = other.self_pairs;
  m.self_shape_pairs = other.self_shape_pairs;
  m.self_step_m.resize(m.self_shape_pairs.size());
  m.self_reach_m.resize(m.self_shape_pairs.size());
}

ArmCollisionChecker::~ArmCollisionChecker() = default;
ArmCollisionChecker::ArmCollisionChecker(ArmCollisionChecker&&) noexcept = default;
ArmCollisionChecker& ArmCollisionChecker::operator=(ArmCollisionChecker&&) noexcept = default;

int ArmCollisionChecker::num_joints() const { return impl_->chain->num_joints(); }

const std::vector<std::pair<int, int>>& ArmCollisionChecker::self_pairs() const {
  return impl_->self_pairs;
}

void ArmCollisionChecker::CheckObjectFromLink(int object_index, int first_link) {
  if (object_index < 0 || object_index >= impl_->num_objects)
    throw std::invalid_argument("ArmCollisionChecker::CheckObjectFromLink: no object " +
                                std::to_string(object_index) + " in a world of " +
                                std::to_string(impl_->num_objects));
  if (first_link < 0)
    throw std::invalid_argument("ArmCollisionChecker::CheckObjectFromLink: first_link must be "
                                ">= 0, got " + std::to_string(first_link));
  for (WorldEntry& w : impl_->world)
    if (w.object_index == object_index) w.first_link = first_link;
}

bool ArmCollisionChecker::IsValid(const VectorJ& q, const ClearanceQuery& query) {
  impl_->Place(q);
  return impl_->Valid(query);
}

ArmDistances ArmCollisionChecker::Distances(const VectorJ& q, const ClearanceQuery& query,
                                            const ArmDistances& bounds) {
  impl_->Place(q);
  return {impl_->WorldDistance(query, bounds.world_m), impl_->SelfDistance(bounds.self_m)};
}

SegmentCheck ArmCollisionChecker::CheckSegment(const VectorJ& q_a, const VectorJ& q_b,
                                               double resolution_rad,
                                               const ClearanceQuery& query) {
  if (!(std::isfinite(resolution_rad) && resolution_rad > 0))
    throw std::invalid_argument(
        "ArmCollisionChecker::CheckSegment: resolution_rad must be positive and finite, got " +
        std::to_string(resolution_rad));
  const int steps = SegmentSteps((q_b - q_a).norm(), resolution_rad);
  if (impl_->aabb_prefilter) return impl_->CheckSegmentWithBounds(q_a, q_b, steps, query);
  // Every pair at every state: what the bounds must answer the same as.
  SegmentCheck check;
  check.min_world_distance_m = std::numeric_limits<double>::infinity();
  for (int k = 0; k <= steps; ++k) {
    impl_->Place(SegmentState(q_a, q_b, k, steps));
    ++check.states_checked;
    check.min_world_distance_m = impl_->WorldDistance(query, check.min_world_distance_m);
    if (!(check.min_world_distance_m > query.world_clearance_m) ||
        !impl_->SelfValid(query.self_clearance_m))
      return check;  // valid stays false
  }
  check.valid = true;
  return check;
}

}  // namespace ajar::geometry
