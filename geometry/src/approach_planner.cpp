// PlanApproach; its OMPL search is ompl_paths.cpp's.
#include "ajar/geometry/approach_planner.h"


#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <sstream>
#include <stdexcept>

#include "ompl_paths.h"

namespace ajar::geometry {
namespace {

std::string Format(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

using internal::StreamSeed;

// The pre-grasp IK's random stream (internal::StreamSeed; PlanRealVectorPath's are 2 to 4).
constexpr std::uint64_t kIkSeeds = 1;

// A double uniform in [0, 1) from 53 bits of the generator: the same on every standard library
// (std::uniform_real_distribution's algorithm is not specified).
double Uniform(std::mt19937_64* rng) { return static_cast<double>((*rng)() >> 11) * 0x1.0p-53; }

// Pre-grasp margins closer than this (normalised: a fraction of the joint's half range) are a
// tie. The binding joint is often one the grasp fixes: the LWR's elbow, whose angle the
// shoulder-to-wrist distance sets, is the same in every redundant solution up to the IK's
// tolerances (its 1e-3 rad on the approach axis moves the wrist centre 0.2 mm, the elbow up to
// some 5e-4 of its half range). Below this the smallest margins differ by IK rounding only (4.5e-6 on
// the kitchen's cupboard_left, where that noise picked a wrist-twisted pre-grasp over the seed
// posture's), so the comparison goes on to the next joint.
constexpr double kMarginTie = 1e-3;

// What the grasp line's motion bound keeps in hand, m: far above the rounding of E's distance
// from the line (some 1e-16 m), far below the tolerance.
constexpr double kLineSlack_m = 1e-9;

// Every joint's normalised limit margin, (distance to the nearer limit) / (half the joint's
// range) in [0, 1], its minimum over the configurations of `line`; sorted ascending.
std::vector<double> SortedLimitMargins(const JointLimits& limits,
                                       const std::vector<VectorJ>& line) {
  const int n = static_cast<int>(limits.lower.size());
  std::vector<double> margins(static_cast<std::size_t>(n), std::numeric_limits<double>::infinity());
  for (const VectorJ& q : line) {
    for (int i = 0; i < n; ++i) {
      const double half_range = (limits.upper[i] - limits.lower[i]) / 2;
      double& m = margins[static_cast<std::size_t>(i)];
      m = std::min(m, std::min(q[i] - limits.lower[i], limits.upper[i] - q[i]) / half_range);
    }
  }
  std::sort(margins.begin(), margins.end());
  return margins;
}

// Whether sorted margins a are farther from the limits than b: the larger smallest margin; within
// kMarginTie the larger second-smallest, and so on (leximin). Equal throughout: false.
bool FartherFromLimits(const std::vector<double>& a, const std::vector<double>& b) {
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
    if (a[i] > b[i] + kMarginTie) return true;
    if (a[i] < b[i] - kMarginTie) return false;
  }
  return false;
}

void CheckRequest(const KinematicChain& chain, const ApproachRequest& request) {
  const int n = chain.num_joints();
  const auto check_q = [&](const VectorJ& q, const std::string& what) {
    if (q.size() != n)
      throw std::invalid_argument("ApproachRequest: " + what + " has " + std::to_string(q.size()) +
                                  " entries, expected " + std::to_string(n));
    if (!q.allFinite()) throw std::invalid_argument("ApproachRequest: " + what + " is not finite");
  };
  check_q(request.q_start, "q_start");
  for (std::size_t k = 0; k < request.ik_seeds.size(); ++k)
    check_q(request.ik_seeds[k], "ik_seeds[" + std::to_string(k) + "]");
  if (!request.grasp.direction_W)
    throw std::invalid_argument(
        "ApproachRequest: the grasp needs a direction_W (the approach axis)");
  if (!request.grasp.p_WE.allFinite() || !request.grasp.direction_W->allFinite() ||
      std::abs(request.grasp.direction_W->norm() - 1) > 1e-9 ||
      std::abs(request.grasp.axis_E.norm() - 1) > 1e-9)
    throw std::invalid_argument(
        "ApproachRequest: the grasp's p_WE must be finite and its direction_W and axis_E unit");
}

void CheckOptions(const ApproachOptions& options) {
  ThrowIfInvalid("ApproachOptions", options.Validate());
}

// The grasp line from q_pregrasp: first the grasp's IK solution from the pre-grasp and the
// straight joint segment to it (one motion, no stop on the way); if that segment leaves the
// Cartesian line or is not valid, IK steps of at most line_step_m along the line, each from the
// previous solution, and the segments between them. nullopt if neither gives a valid line.
struct GraspLine {
  std::vector<VectorJ> q;
  double clearance_m = 0;
};
std::optional<GraspLine> BuildGraspLine(const KinematicChain& chain, const Eigen::Isometry3d& X_WB,
                                        ArmCollisionChecker* checker,
                                        const ApproachRequest& request,
                                        const ApproachOptions& options, const VectorJ& q_pregrasp,
                                        KinematicsData* data) {
  const Eigen::Vector3d& d_W = *request.grasp.direction_W;
  const Eigen::Vector3d p_WP = request.grasp.p_WE - options.standoff_m * d_W;  // pre-grasp point
  const ClearanceQuery query{options.grasp_clearance_m, options.self_clearance_m,
                             request.target_object};
  const auto off_line_m = [&](const VectorJ& q) {
    ForwardKinematics(chain, X_WB, q, data);
    const Eigen::Vector3d p_PE = data->X_WE.translation() - p_WP;
    const double along = std::clamp(p_PE.dot(d_W), 0.0, options.standoff_m);
    return (p_PE - along * d_W).norm();
  };
  // Whether E stays within line_tolerance_m of the line at every state of q_a -> q_b that
  // CheckSegment checks. E's distance from the line (a segment: d_W is unit, CheckRequest)
  // changes no faster than E moves, and E moves at most step_m from one state to the next (its
  // segment levers), so a state that cannot be off the line by that bound (kLineSlack_m kept in
  // hand for rounding) is not solved.
  const int n = chain.num_joints();
  const Eigen::Vector3d p_LE = chain.X_LE().translation();  // E on the last link
  const VectorJ hand_levers = BallMotionLevers(chain, n, p_LE, 0);
  const auto on_line = [&](const VectorJ& q_a, const VectorJ& q_b) {
    const int steps = SegmentSteps((q_b - q_a).norm(), options.motion_resolution_rad);
    double off_m = off_line_m(q_a);
    if (off_m > options.line_tolerance_m) return false;
    const VectorJ dq_abs = (q_b - q_a).cwiseAbs();
    const double step_m =
        SegmentMotionLevers(chain, *data, n, p_LE, 0, hand_levers, dq_abs).dot(dq_abs) / steps;
    int solved = 0;  // the last state solved, off_m its distance
    for (int k = 1; k <= steps; ++k) {
      if (off_m + (k - solved) * step_m <= options.line_tolerance_m - kLineSlack_m) continue;
      off_m = off_line_m(SegmentState(q_a, q_b, k, steps));
      if (off_m > options.line_tolerance_m) return false;
      solved = k;
    }
    return true;
  };
  // Appends the IK solution for the line point at `fraction` (0 pre-grasp, 1 grasp) if the
  // segment to it from the line's last configuration stays on the line and valid.
  const auto extend = [&](GraspLine* line, double fraction) {
    IkTarget target = request.grasp;
    target.p_WE = p_WP + fraction * options.standoff_m * d_W;
    const std::optional<IkResult> step = SolveIk(chain, X_WB, target, line->q.back(), options.ik);
    if (!step) return false;
    if (!on_line(line->q.back(), step->q)) return false;
    const SegmentCheck check =
        checker->CheckSegment(line->q.back(), step->q, options.motion_resolution_rad, query);
    if (!check.valid) return false;
    line->clearance_m = std::min(line->clearance_m, check.min_world_distance_m);
    line->q.push_back(step->q);
    return true;
  };
  const GraspLine empty{{q_pregrasp}, std::numeric_limits<double>::infinity()};
  GraspLine line = empty;
  if (extend(&line, 1.0)) return line;
  line = empty;
  const int steps =
      std::max(1, static_cast<int>(std::ceil(options.standoff_m / options.line_step_m)));
  for (int k = 1; k <= steps; ++k) {
    if (!extend(&line, static_cast<double>(k) / steps)) return std::nullopt;
  }
  return line;
}

// The transit's waypoints re-checked segment by segment; the path's smallest world distance, or
// nullopt if a segment is not valid.
std::optional<double> PathClearance(ArmCollisionChecker* checker,
                                    const std::vector<VectorJ>& path, double resolution_rad,
                                    const ClearanceQuery& query) {
  double clearance_m = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    const SegmentCheck check = checker->CheckSegment(path[k], path[k + 1], resolution_rad, query);
    if (!check.valid) return std::nullopt;
    clearance_m = std::min(clearance_m, check.min_world_distance_m);
  }
  return clearance_m;
}

}  // namespace

ConfigCheck ApproachOptions::Validate() const {
  if (ConfigCheck problem = FirstProblem({
          CheckPositive("standoff_m", standoff_m),
          CheckPositive("world_clearance_m", world_clearance_m),
          CheckNonNegative("self_clearance_m", self_clearance_m),
          CheckPositive("grasp_clearance_m", grasp_clearance_m),
          CheckNonNegative("limit_margin_rad", limit_margin_rad),
          CheckPositive("motion_resolution_rad", motion_resolution_rad),
          CheckPositive("planning_time_s", planning_time_s),
          CheckPositive("planning_iterations", static_cast<double>(planning_iterations)),
          CheckAtLeast("num_random_ik_seeds", num_random_ik_seeds, 0),
          CheckPositive("line_step_m", line_step_m),
          CheckPositive("line_tolerance_m", line_tolerance_m),
          CheckAtLeast("max_simplify_rounds", max_simplify_rounds, 1),
      }))
    return problem;
  if (!(std::isfinite(speed_fraction) && speed_fraction > 0 && speed_fraction <= 1))
    return ConfigProblem{"speed_fraction", FormatValue(speed_fraction), "a value in (0, 1]", ""};
  if (ConfigCheck problem =
          CheckPositive("max_acceleration_rad_per_s2", max_acceleration_rad_per_s2))
    return problem;
  // The pre-grasp is solved with ik's margin and must lie inside the planning space.
  if (!(ik.limit_margin_rad >= limit_margin_rad))
    return ConfigProblem{"ik.limit_margin_rad", FormatValue(ik.limit_margin_rad),
                         "at least limit_margin_rad (" + FormatValue(limit_margin_rad) +
                             "), or a pre-grasp may lie outside the planning space",
                         ""};
  return std::nullopt;
}

const char* ApproachStatusName(ApproachStatus status) {
  switch (status) {
    case ApproachStatus::kSolved:
      return "solved";
    case ApproachStatus::kStartInvalid:
      return "start-invalid";
    case ApproachStatus::kNoIk:
      return "no-ik";
    case ApproachStatus::kNoPath:
      return "no-path";
    case ApproachStatus::kPlanTimeout:
      return "plan-timeout";
  }
  return "unknown";
}

std::optional<PreGrasp> PreGraspIk(const KinematicChain& chain, const Eigen::Isometry3d& X_WB,
                                   ArmCollisionChecker* checker, const ApproachRequest& request,
                                   const ApproachOptions& options) {
  CheckOptions(options);
  CheckRequest(chain, request);
  const int n = chain.num_joints();
  const JointLimits limits = chain.limits();
  std::vector<VectorJ> seeds = request.ik_seeds;
  std::mt19937_64 rng(StreamSeed(options.seed, kIkSeeds));
  for (int k = 0; k < options.num_random_ik_seeds; ++k) {
    VectorJ q(n);
    for (int i = 0; i < n; ++i)
      q[i] = limits.lower[i] + Uniform(&rng) * (limits.upper[i] - limits.lower[i]);
    seeds.push_back(q);
  }

  IkTarget target = request.grasp;
  target.p_WE = request.grasp.p_WE - options.standoff_m * *request.grasp.direction_W;
  const ClearanceQuery transit_query{options.world_clearance_m, options.self_clearance_m, -1};
  KinematicsData data(chain);
  std::optional<PreGrasp> best;
  std::vector<double> best_margins;
  for (int s = 0; s < static_cast<int>(seeds.size()); ++s) {
    const std::optional<IkResult> pre =
        SolveIk(chain, X_WB, target, seeds[static_cast<std::size_t>(s)], options.ik);
    if (!pre) continue;
    // The line starts at the pre-grasp, so each joint's margin over the line is at most its
    // margin there, and FartherFromLimits only grows with its first argument: a pre-grasp that
    // does not beat the best cannot give a line that does, and its line need not be built.
    if (best && !FartherFromLimits(SortedLimitMargins(limits, {pre->q}), best_margins)) continue;
    if (!checker->IsValid(pre->q, transit_query)) continue;
    std::optional<GraspLine> line =
        BuildGraspLine(chain, X_WB, checker, request, options, pre->q, &data);
    if (!line) continue;
    std::vector<double> margins = SortedLimitMargins(limits, line->q);
    if (best && !FartherFromLimits(margins, best_margins)) continue;
    best = PreGrasp{pre->q, std::move(line->q), margins.front(), s, line->clearance_m};
    best_margins = std::move(margins);
  }
  return best;
}

namespace {

// Why the approach cannot start at q_start, or "": outside the planning space `bounds`, or within
// the transit's clearance of the world or of the arm itself.
std::string StartProblem(const VectorJ& q_start, const JointLimits& bounds,
                         ArmCollisionChecker* checker, const ClearanceQuery& query) {
  for (int i = 0; i < q_start.size(); ++i) {
    if (q_start[i] < bounds.lower[i] || q_start[i] > bounds.upper[i])
      return "joint " + std::to_string(i) + " starts at " + Format(q_start[i]) +
             " rad, outside the planning space [" + Format(bounds.lower[i]) + ", " +
             Format(bounds.upper[i]) + "]";
  }
  if (!checker->IsValid(q_start, query))
    return "the start is within the clearance of the world or of the arm itself";
  return "";
}

}  // namespace

ApproachPlan PlanApproach(const KinematicChain& chain, const Eigen::Isometry3d& X_WB,
                          const CollisionWorld& world, const ApproachRequest& request,
                          const ApproachOptions& options) {
  CheckOptions(options);
  CheckRequest(chain, request);
  const auto started = std::chrono::steady_clock::now();
  ApproachPlan plan;
  const auto finish = [&](ApproachStatus status, std::string detail) {
    plan.status = status;
    plan.detail = std::move(detail);
    plan.plan_time_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started)
            .count();
    return plan;
  };

  ArmCollisionChecker checker(
      chain, X_WB, world, options.self_clearance_m,
      options.self_filter != nullptr ? *options.self_filter : SelfCollisionFilter());
  for (const CarriedObject& carried : request.carried_objects)
    checker.CheckObjectFromLink(carried.object_index, carried.first_link);
  const ClearanceQuery transit_query{options.world_clearance_m, options.self_clearance_m, -1};
  JointLimits bounds = chain.limits();
  bounds.lower.array() += options.limit_margin_rad;
  bounds.upper.array() -= options.limit_margin_rad;
  if (const std::string invalid = StartProblem(request.q_start, bounds, &checker, transit_query);
      !invalid.empty())
    return finish(ApproachStatus::kStartInvalid, invalid);

  plan.pregrasp = PreGraspIk(chain, X_WB, &checker, request, options);
  if (!plan.pregrasp)
    return finish(ApproachStatus::kNoIk, "no pre-grasp with a free grasp line from any of " +
                                             std::to_string(request.ik_seeds.size() +
                                                            static_cast<std::size_t>(
                                                                options.num_random_ik_seeds)) +
                                             " seeds");
  const VectorJ& q_goal = plan.pregrasp->q_pregrasp;

  std::vector<VectorJ> transit;
  std::optional<double> clearance;
  const SegmentCheck straight =
      checker.CheckSegment(request.q_start, q_goal, options.motion_resolution_rad, transit_query);
  if (straight.valid) {
    transit = {request.q_start, q_goal};
    clearance = straight.min_world_distance_m;
    plan.straight_transit = true;
  } else {
    const internal::OmplPaths paths = internal::PlanRealVectorPath(
        bounds, [&](const VectorJ& q) { return checker.IsValid(q, transit_query); },
        request.q_start, q_goal, options.motion_resolution_rad, options.planning_iterations,
        options.planning_time_s, options.max_simplify_rounds, options.seed);
    if (paths.planned.empty() && paths.timed_out)
      return finish(ApproachStatus::kPlanTimeout,
                    "RRTConnect reached its safety net of " + Format(options.planning_time_s) +
                        " s after " + std::to_string(paths.iterations) + " of its " +
                        std::to_string(options.planning_iterations) + " iterations");
    if (paths.planned.empty())
      return finish(ApproachStatus::kNoPath, "RRTConnect found no path in " +
                                                 std::to_string(options.planning_iterations) +
                                                 " iterations");
    plan.planned_waypoints = static_cast<int>(paths.planned.size());
    transit = paths.simplified;
    clearance = PathClearance(&checker, transit, options.motion_resolution_rad, transit_query);
    if (!clearance) {
      transit = paths.planned;
      clearance = PathClearance(&checker, transit, options.motion_resolution_rad, transit_query);
    }
    if (!clearance)
      return finish(ApproachStatus::kNoPath,
                    "the planned path failed re-validation at " +
                        Format(options.motion_resolution_rad) + " rad");
  }
  plan.path_clearance_m = *clearance;
  const VectorJ max_speed = options.speed_fraction * chain.velocity_limits();
  const VectorJ max_acceleration =
      VectorJ::Constant(chain.num_joints(), options.max_acceleration_rad_per_s2);
  plan.transit = JointTrajectory::RestToRest(transit, max_speed, max_acceleration);
  // The grasp line is one motion: its IK steps (when the straight joint segment would leave the
  // Cartesian line) are 1 cm apart and nearly collinear, not stops.
  plan.grasp = JointTrajectory::Continuous(plan.pregrasp->grasp_line, max_speed, max_acceleration);
  return finish(ApproachStatus::kSolved, "");
}

}  // namespace ajar::geometry
