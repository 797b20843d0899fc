#include "ajar/geometry/platform_clearance.h"

#include <fcl/narrowphase/detail/gjk_solver_indep.h>

#include <algorithm>
#include <array>
#include <stdexcept>
#include <variant>
#include <vector>

#include "fcl_shapes.h"
#include "shape_bounds.h"

namespace ajar::geometry {
namespace {

using internal::FclShape;

FclShape MakeFclShape(const CollisionShape& shape) {
  return internal::MakeFclShape(shape, "PlatformClearance");
}

struct Placed {
  CollisionShape shape;  // its X_LS: in P for the platform's shapes; unused for the world's
  FclShape fcl_shape;
  Eigen::Isometry3d X_WS = Eigen::Isometry3d::Identity();  // the world's shapes only
  Eigen::AlignedBox3d box_W;                               // likewise
  int object_index = -1;
};

}  // namespace

struct PlatformClearance::Impl {
  std::vector<Placed> platform;
  std::vector<Placed> world;
  fcl::detail::GJKSolver_indep<double> gjk;
};

PlatformClearance::PlatformClearance(const PlatformModel& platform, const CollisionWorld& world) {
  if (platform.shapes.empty())
    throw std::invalid_argument("PlatformClearance: the platform '" + platform.name +
                                "' has no collision shape");
  auto impl = std::make_shared<Impl>();
  for (const CollisionShape& shape : platform.shapes)
    impl->platform.push_back({shape, MakeFclShape(shape), {}, {}, -1});
  for (int i = 0; i < world.num_shapes(); ++i) {
    const WorldShape& w = world.shape(i);
    impl->world.push_back({w.shape, MakeFclShape(w.shape), w.X_WS,
                           internal::BoundingBox(w.shape, w.X_WS), w.object_index});
  }
  impl_ = std::move(impl);
}

int PlatformClearance::num_world_shapes() const { return static_cast<int>(impl_->world.size()); }

int PlatformClearance::Nearest(const Eigen::Isometry3d& X_WP, double range_m,
                               PlatformObstacle* out, int max_out) const {
  const Impl& m = *impl_;
  // The platform's shapes placed once a query, not once per world shape (on the stack: the first
  // kPlacedOnce of them; a platform of more places the rest per pair).
  constexpr std::size_t kPlacedOnce = 8;
  std::array<Eigen::Isometry3d, kPlacedOnce> X_WS_once;
  std::array<Eigen::AlignedBox3d, kPlacedOnce> box_W_once;
  const std::size_t placed_once = std::min(m.platform.size(), kPlacedOnce);
  for (std::size_t k = 0; k < placed_once; ++k) {
    X_WS_once[k] = X_WP * m.platform[k].shape.X_LS;
    box_W_once[k] = internal::BoundingBox(m.platform[k].shape, X_WS_once[k]);
  }
  int count = 0;
  for (const Placed& w : m.world) {
    PlatformObstacle best;
    best.distance_m = range_m;
    bool found = false;
    for (std::size_t k = 0; k < m.platform.size(); ++k) {
      const Placed& p = m.platform[k];
      const Eigen::Isometry3d X_WS = k < placed_once ? X_WS_once[k] : X_WP * p.shape.X_LS;
      const Eigen::AlignedBox3d box_W =
          k < placed_once ? box_W_once[k] : internal::BoundingBox(p.shape, X_WS);
      if (internal::BoxDistance(box_W, w.box_W) > best.distance_m) continue;
      PlatformObstacle o;
      o.object_index = w.object_index;
      double d = 0;
      Eigen::Vector3d p_platform, p_world;
      const bool separated = std::visit(
          [&](const auto& a, const auto& b) {
            return m.gjk.shapeDistance(a, X_WS, b, w.X_WS, &d, &p_platform, &p_world);
          },
          p.fcl_shape, w.fcl_shape);
      if (separated && d > 1e-9) {
        o.distance_m = d;
        o.p_W_on_platform = p_platform;
        o.p_W_on_world = p_world;
        o.n_W = (p_platform - p_world) / d;
      } else {
        // Overlapping: out along the floor, away from the world shape's centre.
        o.distance_m = 0;
        o.p_W_on_platform = X_WS.translation();
        o.p_W_on_world = w.X_WS.translation();
        Eigen::Vector3d away = X_WS.translation() - w.X_WS.translation();
        away.z() = 0;
        o.n_W = away.norm() > 1e-9 ? Eigen::Vector3d(away.normalized()) : Eigen::Vector3d::UnitX();
      }
      if (o.distance_m <= best.distance_m) {
        best = o;
        found = true;
      }
    }
    if (!found) continue;
    // Insert by distance into the caller's buffer, keeping the nearest max_out.
    int at = count;
    while (at > 0 && out[at - 1].distance_m > best.distance_m) --at;
    if (at >= max_out) continue;
    for (int k = std::min(count, max_out - 1); k > at; --k) out[k] = out[k - 1];
    out[at] = best;
    count = std::min(count + 1, max_out);
  }
  return count;
}

}  // namespace ajar::geometry
