// The acceptance checks of a draw (checks.h) and the static forces they bound (random_mechanism.h).
#include "checks.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "ajar/robot/start_grasp.h"
#include "text.h"

namespace ajar::scenario {

using config::MechanismSpec;
using internal::Cross;
using internal::Dot;
using internal::Vec3;

double RequiredHandleForce_N(const MechanismSpec& spec, double mass_kg, const Eigen::Vector3d& p_WC,
                             const Eigen::Vector3d& gravity_W) {
  const Vec3& a = spec.axis_W;
  const double travel = std::isfinite(spec.upper) ? spec.upper : spec.target;
  const double spring = spec.spring_preload + spec.spring_stiffness * travel;
  if (spec.type == MechanismSpec::Type::kPrismatic)
    return mass_kg * std::abs(Dot(gravity_W, a)) + spec.friction + spring;
  auto off_axis = [&](const Vec3& v) { return Vec3(v - Dot(v, a) * a); };
  const Vec3 r_H = off_axis(spec.p_WH - spec.p_WA);
  const Vec3 r_C = off_axis(p_WC - spec.p_WA);
  const Vec3 g_perp = off_axis(gravity_W);
  const double weight_Nm = mass_kg * std::sqrt(Dot(g_perp, g_perp)) * std::sqrt(Dot(r_C, r_C));
  return (weight_Nm + spec.friction + spring) / std::sqrt(Dot(r_H, r_H));
}

double GravityOpeningForce(const MechanismSpec& spec, double mass_kg, const Eigen::Vector3d& p_WC,
                           const Eigen::Vector3d& gravity_W) {
  const Vec3 weight = mass_kg * gravity_W;
  if (spec.type == MechanismSpec::Type::kPrismatic) return Dot(weight, spec.axis_W);
  return Dot(spec.axis_W, Cross(Vec3(p_WC - spec.p_WA), weight));
}

namespace internal {
namespace {

constexpr double kSweepStep_rad = 5.0 * kDeg;  // the base-clearance check's opening steps
constexpr double kSweepStep_m = 0.02;
constexpr double kSweepGrid_m = 0.05;          // body sample points at most this far apart

// Where a point of the moving body is at opening q.
Vec3 Moved(const MechanismSpec& s, const Vec3& p_W, double q) { return s.OpeningMotion_W(q) * p_W; }

// The openings a check visits: 0 .. last in equal steps of at most `step`.
std::vector<double> Openings(double last, double step) {
  const int n = std::max(1, static_cast<int>(std::ceil(last / step)));
  std::vector<double> q(n + 1);
  for (int k = 0; k <= n; ++k) q[k] = last * k / n;
  return q;
}

// Empty if the static force at the handle is within the share of the force limit; else why not.
std::string CheckForce(const RandomMechanism& m, const RandomMechanismRanges& r) {
  if (!(m.required_force_N > r.max_force_share * m.force_limit_N)) return "";
  return "needs " + Format("%.1f", m.required_force_N) + " N at the handle, more than " +
         Num(r.max_force_share) + " of the " + Num(m.force_limit_N) + " N force limit";
}

// Empty if the closed mechanism rests: what gravity and the spring leave must be held by friction,
// or, towards closing, by the stop at 0 (a crank has none); else why not.
std::string CheckAtRest(const RandomMechanism& m, const Vec3& gravity_W) {
  const double drive = GravityOpeningForce(m.spec, m.mass_kg, m.X_WM.translation(), gravity_W) -
                       m.spec.spring_preload;
  const bool stop_at_closed = m.spec.lower == 0;
  if (!(drive > m.spec.friction || (!stop_at_closed && -drive > m.spec.friction))) return "";
  return std::string("does not rest when closed: gravity and spring drive it ") +
         (drive > 0 ? "open" : "shut") + " with " + Format("%.2f", std::abs(drive)) +
         (m.spec.rotates() ? " N m" : " N") + " against " + Format("%.2f", m.spec.friction) +
         " of friction";
}

// Empty if the body keeps clear of the base's vertical line; else why not.
std::string CheckBaseClearance(const RandomMechanism& m, const RandomMechanismRanges& r,
                               const Placement& robot) {
  const MechanismSpec& s = m.spec;
  std::vector<Vec3> points;
  int n[3];
  for (int i = 0; i < 3; ++i)
    n[i] = std::max(1, static_cast<int>(std::ceil(m.body_size_m[i] / kSweepGrid_m)));
  for (int i = 0; i <= n[0]; ++i)
    for (int j = 0; j <= n[1]; ++j)
      for (int k = 0; k <= n[2]; ++k) {
        const Vec3 p_M(m.body_size_m.x() * (static_cast<double>(i) / n[0] - 0.5),
                       m.body_size_m.y() * (static_cast<double>(j) / n[1] - 0.5),
                       m.body_size_m.z() * (static_cast<double>(k) / n[2] - 0.5));
        points.push_back(m.X_WM * p_M);
      }
  const bool rotates = s.type != MechanismSpec::Type::kPrismatic;
  const double last = std::isfinite(s.upper) ? s.upper : kTwoPi;
  for (double q : Openings(last, rotates ? kSweepStep_rad : kSweepStep_m)) {
    // One motion for all the points of an opening (the same transform Moved() forms).
    const Eigen::Isometry3d motion_W = s.OpeningMotion_W(q);
    for (const Vec3& p : points) {
      const Vec3 d = motion_W * p - robot.p_WB;
      const Vec3 horizontal = d - Dot(d, robot.up) * robot.up;
      if (Dot(horizontal, horizontal) < r.base_clearance_m * r.base_clearance_m)
        return "body passes within " + Num(r.base_clearance_m) +
               " m of the robot base's axis at opening " +
               (rotates ? Format("%.0f deg", q / kDeg) : Format("%.3f m", q));
    }
  }
  return "";
}

// Empty if the start grasp is solvable along the handle's path to the target, with the margin at
// both ends; else why not.
std::string CheckReach(const RandomMechanism& m, const RandomMechanismRanges& r,
                       const config::WorldSpec& world, const geometry::KinematicChain& chain) {
  const MechanismSpec& s = m.spec;
  const bool rotates = s.type != MechanismSpec::Type::kPrismatic;
  const std::vector<double> openings =
      Openings(s.target, rotates ? r.reach_path_step_deg * kDeg : r.reach_path_step_m);
  controller::VectorJ q = robot::StartGraspSeed(chain, world.robot, s.p_WH);  // the episode's start
  auto at = [&](double opening) {
    return rotates ? Format("%.0f deg", opening / kDeg) : Format("%.3f m", opening);
  };
  for (std::size_t k = 0; k < openings.size(); ++k) {
    const Vec3 p_WH = Moved(s, s.p_WH, openings[k]);
    const auto solution = robot::SolveStartGrasp(chain, world.robot, p_WH, q);
    if (!solution) return "handle out of reach at opening " + at(openings[k]);
    q = solution->q;
    if (k == 0 || k + 1 == openings.size()) {
      const Vec3 out = p_WH - world.robot.X_WB.translation();
      const Vec3 p_margin = p_WH + r.reach_margin_m * Normalized(out);
      if (!robot::SolveStartGrasp(chain, world.robot, p_margin, q))
        return "no " + Num(r.reach_margin_m) + " m reach margin at opening " + at(openings[k]);
    }
  }
  return "";
}

}  // namespace

std::string RejectionReason(const RandomMechanism& m, const RandomMechanismRanges& r,
                            const config::WorldSpec& world, const Placement& robot,
                            const geometry::KinematicChain& chain) {
  std::string why = CheckForce(m, r);
  if (why.empty()) why = CheckAtRest(m, world.gravity_W);
  if (why.empty()) why = CheckBaseClearance(m, r, robot);
  if (why.empty()) why = CheckReach(m, r, world, chain);
  return why;
}

}  // namespace internal
}  // namespace ajar::scenario
