#pragma once
// The measures of an episode's outcome (EpisodeResult's metric fields, ajar/sim/episode.h),
// accumulated step by step from ground truth the robot never sees. Internal to ajar::sim.
//
// Real-time contract: the Observe* calls and RecordContacts without contacts allocate nothing
// (a contact's first report copies its body names once).
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "ajar/controller/types.h"
#include "ajar/geometry/base_zone.h"
#include "ajar/geometry/kinematic_chain.h"
#include "ajar/geometry/platform.h"
#include "ajar/physics/bullet_world.h"
#include "ajar/sim/episode.h"

namespace ajar::sim {

/// The peak force and the perpendicular ratio ignore the first 20 ms after the hand-over.
inline constexpr double kForceSettleTime_s = 0.02;
/// The estimate error counts once the handle has travelled 2 cm.
inline constexpr double kEstimateTravel_m = 0.02;
/// Below this handle force its direction is noise: the step does not count in the ratio.
inline constexpr double kMinForceForRatio_N = 1.0;

/// Ground truth of a mobile robot's platform and the arm's distances to it (the robot's geometry
/// at the true configuration: the simulator's bodies are built from the same model).
class BaseMetrics {
 public:
  /// `chain` and `platform` must outlive the metrics; `zone` is the critical zone's (mobile.zone).
  BaseMetrics(const geometry::KinematicChain& chain, const geometry::PlatformModel& platform,
              const geometry::BaseZoneParams& zone);
  /// The platform frame at X_WP, the arm at q (n x 1).
  void Observe(const Eigen::Isometry3d& X_WP, const controller::VectorJ& q);
  /// min_arm_base_distance_m, min_arm_zone_distance_m, base_travel_m, base_rotation_deg.
  void WriteTo(EpisodeResult* result) const;

 private:
  // The minima are computed only at the steps that could lower them (BaseMetrics::Observe).
  struct Bound {
    std::vector<Eigen::Vector3d> ends_P;  // per capsule, its ends in P when last computed
    std::vector<double> floor_m;          // per capsule, its link's distance then
  };
  // The smallest distance a capsule can have now by `bound`'s state (ends_P_ placed).
  double LowerBound(const Bound& bound) const;
  // The step's smallest distance to `zone`, and `bound` set from it.
  double Smallest(const geometry::BaseZone& zone, const Eigen::Isometry3d& X_WP, Bound* bound);

  const geometry::KinematicChain& chain_;
  const geometry::PlatformModel& platform_;
  geometry::BaseZone zone_;
  geometry::BaseZone body_;  // the platform's own boxes: a box zone without margin or height
  geometry::KinematicsData data_;
  std::vector<geometry::ZoneDistance> distances_;
  std::vector<Eigen::Vector3d> ends_L_;  // per capsule (zone_'s and body_'s are the same): its
                                         // segment's two ends in its link's frame
  std::vector<Eigen::Vector3d> ends_P_;  // the same in P, this step
  Bound zone_bound_, body_bound_;
  Eigen::Isometry3d last_X_WP_ = Eigen::Isometry3d::Identity();
  bool first_ = true;
  double min_body_m_ = 0, min_zone_m_ = 0, travel_m_ = 0, rotation_deg_ = 0;
};

/// Everything an episode measures, one accumulator per episode. Contacts count from the start
/// (the approach's too); the rest from the hand-over on (StartControl).
class EpisodeMetrics {
 public:
  /// The arm's joint position limits (n x 1 each), the most control steps the episode can take
  /// (room for the handle forces' percentile is made once, here) and the limit the controller
  /// states it keeps the force under (ControllerFactory::force_limit_N; nullopt: none).
  EpisodeMetrics(const controller::JointLimits& limits, long max_control_steps,
                 std::optional<double> force_limit_N);
  /// Measures the platform too (BaseMetrics); the arguments as there.
  void MeasureBase(const geometry::KinematicChain& chain, const geometry::PlatformModel& platform,
                   const geometry::BaseZoneParams& zone);
  /// Adds the robot's contacts after one step of dt_s (the grasp is not one): contact time, the
  /// first contact, the largest contact force, and the platform's ("base/...") share. Whether
  /// there were any.
  bool RecordContacts(const std::vector<physics::ContactReport>& contacts, double dt_s);

  /// The hand-over: the arm at q (n x 1), the platform at X_WP, the handle at p_WH.
  void StartControl(const controller::VectorJ& q, const Eigen::Isometry3d& X_WP,
                    const Eigen::Vector3d& p_WH);
  /// After a step: the arm's configuration q (n x 1), the platform at X_WP and the gap the grasp
  /// constraint let open, m.
  void ObservePosture(const controller::VectorJ& q, const Eigen::Isometry3d& X_WP,
                      double grasp_error_m);
  /// After a step: time since the hand-over, the handle's point and unit tangent, the force the
  /// robot applies to it f_WH (N) and the controller's constraint estimate d_hat_W (unit).
  void ObserveHandle(double time_s, const Eigen::Vector3d& p_WH, const Eigen::Vector3d& tangent_W,
                     const Eigen::Vector3d& f_WH, const Eigen::Vector3d& d_hat_W);
  /// The step in which the grasp let go: its force counts towards the peak, settled or not.
  void ObserveGraspLoss(const Eigen::Vector3d& f_WH);

  /// Writes every metric field of `result` (peak_force_N ... max_contact_force_N, the platform's
  /// with MeasureBase); those not measured yet are 0 (force_above_limit_share: nullopt without
  /// a stated limit).
  void WriteTo(EpisodeResult* result) const;

  double handle_travel_m() const { return handle_travel_m_; }

 private:
  controller::JointLimits limits_;
  std::optional<BaseMetrics> base_;
  // From the hand-over.
  Eigen::Vector3d p_WH_last_ = Eigen::Vector3d::Zero();
  double min_limit_margin_rad_ = 0;
  std::optional<double> force_limit_N_;
  double peak_force_N_ = 0;
  double start_peak_force_N_ = 0;  // over the first kForceSettleTime_s
  double perp_sum_ = 0;
  long perp_count_ = 0;
  // Steps after the first 20 ms: their handle force magnitudes (for the 99th percentile), how
  // many passed the limit and the summed force across the motion.
  std::vector<double> settled_forces_N_;
  long above_limit_count_ = 0;
  double perp_force_sum_N_ = 0;
  double max_estimate_error_deg_ = 0;
  double handle_travel_m_ = 0;
  double max_grasp_error_m_ = 0;
  // From the start.
  double arm_contact_time_s_ = 0;
  double base_contact_time_s_ = 0;
  double max_contact_force_N_ = 0;
  std::string first_contact_, first_base_contact_;
};

}  // namespace ajar::sim
