#include "ajar/geometry/self_collision.h"

#include <tinyxml.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <random>
#include <sstream>

#include "fcl_shapes.h"
#include "shape_bounds.h"
#include "urdf_common.h"

namespace ajar::geometry {
namespace {

using internal::FclShape;

// The chain's shapes, placed by forward kinematics at the configurations asked for.
class LinkShapes {
 public:
  explicit LinkShapes(const KinematicChain& chain) : chain_(chain), data_(chain) {
    for (int i = 0; i < static_cast<int>(chain.links().size()); ++i) {
      for (const CollisionShape& shape : chain.links()[static_cast<std::size_t>(i)].collisions)
        shapes_.push_back({i, shape, internal::MakeFclShape(shape, "SelfCollisionFilter")});
    }
    X_WS_.resize(shapes_.size());
    box_W_.resize(shapes_.size());
  }

  void Place(const VectorJ& q) {
    ForwardKinematics(chain_, Eigen::Isometry3d::Identity(), q, &data_);
    for (std::size_t s = 0; s < shapes_.size(); ++s) {
      X_WS_[s] = data_.X_WL[static_cast<std::size_t>(shapes_[s].link)] * shapes_[s].shape.X_LS;
      box_W_[s] = internal::BoundingBox(shapes_[s].shape, X_WS_[s]);
    }
  }

  bool HasShapes(int link) const {
    return std::any_of(shapes_.begin(), shapes_.end(),
                       [link](const Shape& s) { return s.link == link; });
  }

  // Whether a shape of link i overlaps (or touches) one of link j.
  bool Overlap(int i, int j) const {
    for (std::size_t a = 0; a < shapes_.size(); ++a) {
      if (shapes_[a].link != i) continue;
      for (std::size_t b = 0; b < shapes_.size(); ++b) {
        if (shapes_[b].link != j) continue;
        if (internal::BoxDistance(box_W_[a], box_W_[b]) > 0) continue;
        if (internal::PairDistance(gjk_, shapes_[a].fcl, X_WS_[a], shapes_[b].fcl, X_WS_[b]) <= 0)
          return true;
      }
    }
    return false;
  }

  // The deepest penetration between a shape of link i and one of link j (0: none).
  double Depth(int i, int j) const {
    double deepest = 0;
    for (std::size_t a = 0; a < shapes_.size(); ++a) {
      if (shapes_[a].link != i) continue;
      for (std::size_t b = 0; b < shapes_.size(); ++b) {
        if (shapes_[b].link != j) continue;
        if (internal::BoxDistance(box_W_[a], box_W_[b]) > 0) continue;
        std::visit(
            [&](const auto& shape_a, const auto& shape_b) {
              std::vector<fcl::ContactPoint<double>> contacts;
              if (!gjk_.shapeIntersect(shape_a, X_WS_[a], shape_b, X_WS_[b], &contacts)) return;
              for (const auto& contact : contacts)
                deepest = std::max(deepest, contact.penetration_depth);
            },
            shapes_[a].fcl, shapes_[b].fcl);
      }
    }
    return deepest;
  }

 private:
  struct Shape {
    int link = 0;
    CollisionShape shape;
    FclShape fcl;
  };
  const KinematicChain& chain_;
  KinematicsData data_;
  std::vector<Shape> shapes_;
  std::vector<Eigen::Isometry3d> X_WS_;
  std::vector<Eigen::AlignedBox3d> box_W_;
  fcl::detail::GJKSolver_indep<double> gjk_;
};

VectorJ ZeroClamped(const KinematicChain& chain) {
  const JointLimits limits = chain.limits();
  return VectorJ::Zero(chain.num_joints()).cwiseMax(limits.lower).cwiseMin(limits.upper);
}

std::pair<int, int> Ordered(int i, int j) { return {std::min(i, j), std::max(i, j)}; }

}  // namespace

const char* ToString(SelfPairReason reason) {
  switch (reason) {
    case SelfPairReason::kAdjacent: return "adjacent";
    case SelfPairReason::kDefault: return "default";
    case SelfPairReason::kAlways: return "always";
    case SelfPairReason::kSrdf: return "srdf";
  }
  return "?";
}

std::vector<std::string> UrdfLinkNames(const std::string& path) {
  const urdf::ModelInterfaceSharedPtr model =
      internal::ParseUrdfOrThrow(internal::ReadUrdfFile(path), path);
  std::vector<std::string> names;
  for (const auto& [name, link] : model->links_) names.push_back(name);
  return names;
}

std::vector<SrdfDisabledPair> ReadSrdfDisabledCollisions(
    const std::string& path, const std::vector<std::string>& urdf_links) {
  TiXmlDocument document(path.c_str());
  if (!document.LoadFile()) {
    if (document.ErrorId() == TiXmlBase::TIXML_ERROR_OPENING_FILE)
      throw ModelError(path, "cannot open the SRDF file");
    throw ModelError(path + ":" + std::to_string(document.ErrorRow()),
                     std::string("not a valid SRDF (XML): ") + document.ErrorDesc());
  }
  const TiXmlElement* robot = document.RootElement();
  if (robot == nullptr || std::string(robot->Value()) != "robot")
    throw ModelError(path, "not an SRDF: expected a <robot> root element");
  std::vector<SrdfDisabledPair> pairs;
  for (const TiXmlElement* e = robot->FirstChildElement("disable_collisions"); e != nullptr;
       e = e->NextSiblingElement("disable_collisions")) {
    SrdfDisabledPair pair;
    pair.line = e->Row();
    const std::string where = path + ":" + std::to_string(pair.line);
    for (const char* attribute : {"link1", "link2"}) {
      const char* value = e->Attribute(attribute);
      if (value == nullptr)
        throw ModelError(where, std::string("<disable_collisions> without ") + attribute +
                                    ": expected link1 and link2, links of the robot's URDF");
      if (std::find(urdf_links.begin(), urdf_links.end(), value) == urdf_links.end())
        throw ModelError(where, std::string("<disable_collisions> ") + attribute + "='" + value +
                                    "': expected a link of the robot's URDF, and it has none of "
                                    "that name");
      (std::string(attribute) == "link1" ? pair.link1 : pair.link2) = value;
    }
    if (const char* reason = e->Attribute("reason")) pair.reason = reason;
    pairs.push_back(std::move(pair));
  }
  return pairs;
}

SelfCollisionFilter SelfCollisionFilter::Compute(const KinematicChain& chain,
                                                 const std::vector<SrdfDisabledPair>& srdf,
                                                 const std::vector<VectorJ>& postures) {
  SelfCollisionFilter filter;
  LinkShapes shapes(chain);
  const int num_links = static_cast<int>(chain.links().size());
  std::vector<std::pair<int, int>> candidates;  // non-adjacent pairs with shapes on both links
  for (int i = 0; i < num_links; ++i) {
    if (!shapes.HasShapes(i)) continue;
    if (i + 1 < num_links && shapes.HasShapes(i + 1))
      filter.filtered_.push_back({i, i + 1, SelfPairReason::kAdjacent, ""});
    for (int j = i + 2; j < num_links; ++j)
      if (shapes.HasShapes(j)) candidates.emplace_back(i, j);
  }
  std::vector<bool> joined(candidates.size(), true);
  std::vector<VectorJ> at_rest{ZeroClamped(chain)};
  at_rest.insert(at_rest.end(), postures.begin(), postures.end());
  for (const VectorJ& q : at_rest) {
    shapes.Place(q);
    for (std::size_t p = 0; p < candidates.size(); ++p)
      joined[p] = joined[p] && shapes.Overlap(candidates[p].first, candidates[p].second);
  }
  std::vector<std::pair<int, int>> open;
  for (std::size_t p = 0; p < candidates.size(); ++p) {
    const auto [i, j] = candidates[p];
    if (joined[p]) filter.filtered_.push_back({i, j, SelfPairReason::kDefault, ""});
    else open.emplace_back(i, j);
  }
  // "always": std::mt19937_64's sequence is fixed by the standard (its distributions are not),
  // so every platform samples the same configurations.
  const JointLimits limits = chain.limits();
  const int n = chain.num_joints();
  const int allowed_apart = static_cast<int>(std::floor((1 - kAlwaysShare) * kFilterSamples));
  std::vector<int> apart(open.size(), 0);
  std::mt19937_64 random(0x73656c66);
  VectorJ q(n);
  for (int sample = 0; sample < kFilterSamples; ++sample) {
    bool any_left = false;
    for (std::size_t p = 0; p < open.size(); ++p) any_left = any_left || apart[p] <= allowed_apart;
    if (!any_left) break;
    for (int k = 0; k < n; ++k) {
      const double u = static_cast<double>(random() >> 11) * 0x1p-53;
      q[k] = limits.lower[k] + u * (limits.upper[k] - limits.lower[k]);
    }
    shapes.Place(q);
    for (std::size_t p = 0; p < open.size(); ++p) {
      if (apart[p] <= allowed_apart && !shapes.Overlap(open[p].first, open[p].second)) ++apart[p];
    }
  }
  for (std::size_t p = 0; p < open.size(); ++p) {
    if (apart[p] <= allowed_apart)
      filter.filtered_.push_back({open[p].first, open[p].second, SelfPairReason::kAlways, ""});
  }
  for (const SrdfDisabledPair& pair : srdf) {
    const auto a = chain.FindFrame(pair.link1);
    const auto b = chain.FindFrame(pair.link2);
    if (!a || !b || a->first == b->first) continue;
    const auto [i, j] = Ordered(a->first, b->first);
    if (!filter.Checked(i, j)) continue;
    std::string detail = pair.reason.empty() ? "" : pair.reason + ", ";
    filter.filtered_.push_back({i, j, SelfPairReason::kSrdf, detail + "line " + std::to_string(pair.line)});
  }
  std::sort(filter.filtered_.begin(), filter.filtered_.end(),
            [](const FilteredPair& x, const FilteredPair& y) {
              return std::make_pair(x.link_a, x.link_b) < std::make_pair(y.link_a, y.link_b);
            });
  return filter;
}

bool SelfCollisionFilter::Checked(int i, int j) const {
  const auto [a, b] = Ordered(i, j);
  if (b - a <= 1) return false;
  return std::none_of(filtered_.begin(), filtered_.end(), [a = a, b = b](const FilteredPair& f) {
    return f.link_a == a && f.link_b == b;
  });
}

std::vector<std::pair<int, int>> SelfCollisionFilter::CheckedPairs(
    const KinematicChain& chain) const {
  std::vector<std::pair<int, int>> pairs;
  const int num_links = static_cast<int>(chain.links().size());
  for (int i = 0; i < num_links; ++i) {
    if (chain.links()[static_cast<std::size_t>(i)].collisions.empty()) continue;
    for (int j = i + 2; j < num_links; ++j) {
      if (!chain.links()[static_cast<std::size_t>(j)].collisions.empty() && Checked(i, j))
        pairs.emplace_back(i, j);
    }
  }
  return pairs;
}

std::optional<SelfOverlap> DeepestSelfOverlap(const KinematicChain& chain,
                                              const SelfCollisionFilter& filter, const VectorJ& q) {
  LinkShapes shapes(chain);
  shapes.Place(q);
  std::optional<SelfOverlap> deepest;
  for (const auto& [i, j] : filter.CheckedPairs(chain)) {
    if (!shapes.Overlap(i, j)) continue;
    const double depth = shapes.Depth(i, j);
    if (!deepest || depth > deepest->depth_m) deepest = SelfOverlap{i, j, depth};
  }
  return deepest;
}

std::string Describe(const KinematicChain& chain, const SelfOverlap& overlap) {
  std::ostringstream out;
  out << "links '" << chain.links()[static_cast<std::size_t>(overlap.link_a)].name << "' and '"
      << chain.links()[static_cast<std::size_t>(overlap.link_b)].name << "' overlap by "
      << std::fixed << std::setprecision(1) << overlap.depth_m * 1e3 << " mm";
  return out.str();
}

}  // namespace ajar::geometry
