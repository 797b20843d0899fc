#include "episode_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string_view>

namespace ajar::sim {

using controller::VectorJ;

namespace {

// The platform's own boxes: a box zone with no margin, no higher than the platform.
geometry::BaseZoneParams BodyOnly(geometry::BaseZoneParams zone) {
  zone.shape = geometry::BaseZoneParams::Shape::kBox;
  zone.margin_m = 0;
  zone.height_m = 0;
  return zone;
}

// Room for "<a> ~ <b>" of two long body names (a longer pair allocates once, when first seen).
constexpr std::size_t kContactNameRoom = 256;

bool IsBase(std::string_view body) { return body.substr(0, 5) == "base/"; }

// "<a> ~ <b>" into `out`, in the room it has (EpisodeMetrics makes it).
void Name(const physics::ContactReport& contact, std::string* out) {
  out->assign(contact.body_a).append(" ~ ").append(contact.body_b);
}

}  // namespace

BaseMetrics::BaseMetrics(const geometry::KinematicChain& chain,
                         const geometry::PlatformModel& platform,
                         const geometry::BaseZoneParams& zone)
    : chain_(chain),
      platform_(platform),
      zone_(chain, platform, zone),
      body_(chain, platform, BodyOnly(zone)),
      data_(chain),
      distances_(static_cast<std::size_t>(std::max(zone_.num_links(), body_.num_links()))) {
  for (const geometry::LinkCapsule& capsule : zone_.capsules()) {
    const Eigen::Vector3d half_C(0, 0, 0.5 * capsule.length_m);
    ends_L_.push_back(capsule.X_LC * -half_C);
    ends_L_.push_back(capsule.X_LC * half_C);
  }
  ends_P_.resize(ends_L_.size());
  for (Bound* bound : {&zone_bound_, &body_bound_}) {
    bound->ends_P.assign(ends_L_.size(), Eigen::Vector3d::Zero());
    bound->floor_m.assign(zone_.capsules().size(), 0.0);
  }
}

// Relative to the platform, and so to the zone and the platform's shapes (fixed in P), no point of
// a capsule has moved farther than the farther of its segment's ends since its distance was last
// computed, nor has that distance changed more.
double BaseMetrics::LowerBound(const Bound& bound) const {
  double lowest_m = std::numeric_limits<double>::infinity();
  for (std::size_t c = 0; c < bound.floor_m.size(); ++c) {
    const double moved_m = std::max((ends_P_[2 * c] - bound.ends_P[2 * c]).norm(),
                                    (ends_P_[2 * c + 1] - bound.ends_P[2 * c + 1]).norm());
    lowest_m = std::min(lowest_m, bound.floor_m[c] - moved_m);
  }
  return lowest_m;
}

double BaseMetrics::Smallest(const geometry::BaseZone& zone, const Eigen::Isometry3d& X_WP,
                             Bound* bound) {
  const int count = zone.Distances(data_, X_WP, distances_.data());
  double d = std::numeric_limits<double>::infinity();
  for (int i = 0; i < count; ++i) d = std::min(d, distances_[static_cast<std::size_t>(i)].distance_m);
  const std::vector<geometry::LinkCapsule>& capsules = zone.capsules();
  for (std::size_t c = 0; c < capsules.size(); ++c) {
    for (int e = 0; e < count; ++e) {
      const geometry::ZoneDistance& link = distances_[static_cast<std::size_t>(e)];
      if (link.link_index == capsules[c].link_index) bound->floor_m[c] = link.distance_m;
    }
  }
  bound->ends_P = ends_P_;  // the same size: no allocation
  return d;
}

void BaseMetrics::Observe(const Eigen::Isometry3d& X_WP, const VectorJ& q) {
  geometry::ForwardKinematics(chain_, X_WP * platform_.X_PA, q, &data_);
  const Eigen::Isometry3d X_PW = X_WP.inverse();
  const std::vector<geometry::LinkCapsule>& capsules = zone_.capsules();
  for (std::size_t c = 0; c < capsules.size(); ++c) {
    const Eigen::Isometry3d& X_WL = data_.X_WL[static_cast<std::size_t>(capsules[c].link_index)];
    for (std::size_t end = 2 * c; end < 2 * c + 2; ++end) ends_P_[end] = X_PW * (X_WL * ends_L_[end]);
  }
  // A step is computed where it could lower a minimum: a capsule's bound within kSkipSlack_m (room
  // for the distance solvers' tolerances) of it. The minima are those of every step.
  constexpr double kSkipSlack_m = 1e-3;
  const bool zone_needed = first_ || !(LowerBound(zone_bound_) > min_zone_m_ + kSkipSlack_m);
  const double zone_m = zone_needed ? Smallest(zone_, X_WP, &zone_bound_) : 0;
  // The zone holds the platform, so no link is nearer the platform than the zone: a step whose
  // zone distance is no smaller than the closest approach to the platform so far cannot set a
  // new one, and its platform distance is not computed (the minimum stays exact).
  const bool body_needed =
      first_ || ((!zone_needed || zone_m < min_body_m_) &&
                 !(LowerBound(body_bound_) > min_body_m_ + kSkipSlack_m));
  if (body_needed) {
    const double body_m = Smallest(body_, X_WP, &body_bound_);
    min_body_m_ = first_ ? body_m : std::min(min_body_m_, body_m);
  }
  if (first_) {
    min_zone_m_ = zone_m;
  } else {
    if (zone_needed) min_zone_m_ = std::min(min_zone_m_, zone_m);
    travel_m_ += (X_WP.translation() - last_X_WP_.translation()).norm();
    const Eigen::AngleAxisd turn(last_X_WP_.linear().transpose() * X_WP.linear());
    rotation_deg_ += std::abs(turn.angle()) * 180.0 / M_PI;
  }
  first_ = false;
  last_X_WP_ = X_WP;
}

void BaseMetrics::WriteTo(EpisodeResult* result) const {
  result->min_arm_base_distance_m = min_body_m_;
  result->min_arm_zone_distance_m = min_zone_m_;
  result->base_travel_m = travel_m_;
  result->base_rotation_deg = rotation_deg_;
}

EpisodeMetrics::EpisodeMetrics(const controller::JointLimits& limits, long max_control_steps,
                               std::optional<double> force_limit_N)
    : limits_(limits), force_limit_N_(force_limit_N) {
  settled_forces_N_.reserve(static_cast<std::size_t>(std::max(max_control_steps, 0L)) + 1);
  // The first contacts' names are written in a step: room for two long body names.
  first_contact_.reserve(kContactNameRoom);
  first_base_contact_.reserve(kContactNameRoom);
}

void EpisodeMetrics::MeasureBase(const geometry::KinematicChain& chain,
                                 const geometry::PlatformModel& platform,
                                 const geometry::BaseZoneParams& zone) {
  base_.emplace(chain, platform, zone);
}

bool EpisodeMetrics::RecordContacts(const std::vector<physics::ContactReport>& contacts,
                                    double dt_s) {
  if (contacts.empty()) return false;
  arm_contact_time_s_ += dt_s;
  if (first_contact_.empty())
    Name(contacts.front(), &first_contact_);
  bool base_touched = false;
  for (const physics::ContactReport& contact : contacts) {
    max_contact_force_N_ = std::max(max_contact_force_N_, contact.normal_force_N);
    const bool base = IsBase(contact.body_a) || IsBase(contact.body_b);
    if (base && first_base_contact_.empty())
      Name(contact, &first_base_contact_);
    base_touched = base_touched || base;
  }
  if (base_touched) base_contact_time_s_ += dt_s;
  return true;
}

namespace {

// The smallest distance of q (n x 1) from either of its limits, rad (< 0: beyond one).
double LimitMargin_rad(const controller::JointLimits& limits, const VectorJ& q) {
  return std::min((q - limits.lower).minCoeff(), (limits.upper - q).minCoeff());
}

}  // namespace

void EpisodeMetrics::StartControl(const VectorJ& q, const Eigen::Isometry3d& X_WP,
                                  const Eigen::Vector3d& p_WH) {
  min_limit_margin_rad_ = LimitMargin_rad(limits_, q);
  if (base_) base_->Observe(X_WP, q);
  p_WH_last_ = p_WH;
}

void EpisodeMetrics::ObservePosture(const VectorJ& q, const Eigen::Isometry3d& X_WP,
                                    double grasp_error_m) {
  min_limit_margin_rad_ = std::min(min_limit_margin_rad_, LimitMargin_rad(limits_, q));
  if (base_) base_->Observe(X_WP, q);
  max_grasp_error_m_ = std::max(max_grasp_error_m_, grasp_error_m);
}

void EpisodeMetrics::ObserveHandle(double time_s, const Eigen::Vector3d& p_WH,
                                   const Eigen::Vector3d& tangent_W, const Eigen::Vector3d& f_WH,
                                   const Eigen::Vector3d& d_hat_W) {
  handle_travel_m_ += (p_WH - p_WH_last_).norm();
  p_WH_last_ = p_WH;
  const double force = f_WH.norm();
  if (time_s <= kForceSettleTime_s) start_peak_force_N_ = std::max(start_peak_force_N_, force);
  if (time_s > kForceSettleTime_s) {
    peak_force_N_ = std::max(peak_force_N_, force);
    const double f_perp_N = (f_WH - f_WH.dot(tangent_W) * tangent_W).norm();
    if (force > kMinForceForRatio_N) {
      perp_sum_ += f_perp_N / force;
      ++perp_count_;
    }
    // Within the room made at construction (max_control_steps), so no allocation.
    if (settled_forces_N_.size() < settled_forces_N_.capacity()) settled_forces_N_.push_back(force);
    if (force_limit_N_ && force > *force_limit_N_) ++above_limit_count_;
    perp_force_sum_N_ += f_perp_N;
  }
  if (handle_travel_m_ >= kEstimateTravel_m) {
    const double cosine = std::clamp(d_hat_W.dot(tangent_W), -1.0, 1.0);
    max_estimate_error_deg_ = std::max(max_estimate_error_deg_, std::acos(cosine) * 180.0 / M_PI);
  }
}

void EpisodeMetrics::ObserveGraspLoss(const Eigen::Vector3d& f_WH) {
  peak_force_N_ = std::max(peak_force_N_, f_WH.norm());
}

void EpisodeMetrics::WriteTo(EpisodeResult* result) const {
  result->peak_force_N = peak_force_N_;
  result->start_peak_force_N = start_peak_force_N_;
  result->perp_force_ratio = perp_count_ > 0 ? perp_sum_ / static_cast<double>(perp_count_) : 0.0;
  result->max_estimate_error_deg = max_estimate_error_deg_;
  const long settled = static_cast<long>(settled_forces_N_.size());
  result->p99_force_N = 0;
  if (settled > 0) {
    // Nearest rank: the smallest force that at least 99% of the settled steps do not exceed.
    std::vector<double> sorted = settled_forces_N_;
    const auto rank = static_cast<std::size_t>(std::ceil(0.99 * static_cast<double>(settled))) - 1;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(rank),
                     sorted.end());
    result->p99_force_N = sorted[rank];
  }
  result->force_above_limit_share = std::nullopt;
  if (force_limit_N_)
    result->force_above_limit_share =
        settled > 0 ? static_cast<double>(above_limit_count_) / static_cast<double>(settled) : 0.0;
  result->mean_perp_force_N = settled > 0 ? perp_force_sum_N_ / static_cast<double>(settled) : 0.0;
  result->handle_travel_m = handle_travel_m_;
  result->max_grasp_error_m = max_grasp_error_m_;
  result->min_joint_limit_margin_deg = min_limit_margin_rad_ * 180.0 / M_PI;
  result->arm_contact_time_s = arm_contact_time_s_;
  result->max_contact_force_N = max_contact_force_N_;
  result->first_contact = first_contact_;
  result->base_contact_time_s = base_contact_time_s_;
  result->first_base_contact = first_base_contact_;
  if (base_) base_->WriteTo(result);
}

}  // namespace ajar::sim
