// ArmCollisionChecker on FCL 0.7's GJK, called directly on shapes built once (as base_zone.cpp
// does): fcl::distance() on collision objects would allocate per query.
#include "ajar/geometry/arm_collision_checker.h"

#include <fcl/narrowphase/detail/gjk_solver_indep.h>

#include <algorithm>
#include <cmath>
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

struct ArmShape {
  int link_index = 0;
  CollisionShape shape;  // its X_LS places it in the link frame
  FclShape fcl_shape;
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

  // Workspace of one check.
  KinematicsData data;
  std::vector<Eigen::Isometry3d> X_WS;    // per arm shape
  std::vector<Eigen::AlignedBox3d> box_W;  // per arm shape

  Impl(const KinematicChain& c, const Eigen::Isometry3d& X_WB_in) : chain(&c), X_WB(X_WB_in), data(c) {}

  void Place(const VectorJ& q) {
    ForwardKinematics(*chain, X_WB, q, &data);
    for (std::size_t s = 0; s < arm.size(); ++s) {
      X_WS[s] = data.X_WL[static_cast<std::size_t>(arm[s].link_index)] * arm[s].shape.X_LS;
      box_W[s] = internal::BoundingBox(arm[s].shape, X_WS[s]);
    }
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

  double SelfDistance(double best) const {
    for (const auto& [a, b] : self_shape_pairs) {
      const auto ia = static_cast<std::size_t>(a), ib = static_cast<std::size_t>(b);
      if (aabb_prefilter && internal::BoxDistance(box_W[ia], box_W[ib]) >= best) continue;
      best = std::min(
          best, PairDistance(gjk, arm[ia].fcl_shape, X_WS[ia], arm[ib].fcl_shape, X_WS[ib]));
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
      m.arm.push_back({i, shape, MakeFclShape(shape)});
  }
  for (int i = 0; i < world.num_shapes(); ++i) {
    const WorldShape& w = world.shape(i);
    m.world.push_back({w.object_index, MakeFclShape(w.shape), w.X_WS,
                       internal::BoundingBox(w.shape, w.X_WS)});
  }
  m.num_objects = world.num_objects();
  m.X_WS.resize(m.arm.size());
  m.box_W.resize(m.arm.size());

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
  SegmentCheck check;
  check.min_world_distance_m = std::numeric_limits<double>::infinity();
  for (int k = 0; k <= steps; ++k) {
    const double s = static_cast<double>(k) / steps;
    impl_->Place(q_a + s * (q_b - q_a));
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
