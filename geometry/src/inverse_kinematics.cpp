// Damped least-squares inverse kinematics (Wampler's DLS, Nakamura's null-space posture term).
// Runs at set-up and planning time, not in the control cycle, so it may allocate.
#include "ajar/geometry/inverse_kinematics.h"

#include <Eigen/Cholesky>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

namespace ajar::geometry {
namespace {

// Largest change of any joint in one iteration, rad (m for prismatic joints). Linearisation holds
// for steps well under a radian; the whole step is scaled, so its direction is kept.
constexpr double kMaxStep = 0.2;

// A solve whose joints have all moved less than kStallMotion (rad, or m) over the last
// kStallWindow iterations has stalled short of the tolerances, at a fixed point of the damped
// step held against the limits or at a singularity. On the suites of bench/suites/ (panda,
// shipped_arms, from_home, tune_zone, user_robot, force_bound, random_grid) such solves ran to
// max_iterations and took 80% of all IK iterations (3.3M of 4.2M); none of the 76k solves that
// converged moved less than 1.9e-4 over any 20 iterations, 19 times this bound.
constexpr int kStallWindow = 20;
constexpr double kStallMotion = 1e-5;
// A stall can also be an unstable fixed point of the step (a symmetric posture with joints on
// their bounds, say) that rounding lets the solve leave after all: a probe, the iteration run from
// the stall with its free joints pushed kProbeKick aside, tells it from a stable one by whether it
// converges or gets kProbeDescent below the stall's task error within kProbeIterations (`leaves`
// in SolveIk). Growing from the kick, a departure needs about a sixth of the iterations it needs
// from rounding (1e-16): 80 cover departures that rounding would make within some 500.
constexpr double kProbeKick = 1e-4;     // rad (m)
constexpr double kProbeDescent = 0.01;  // a 1% lower task error is a way out
constexpr int kProbeIterations = 80;
constexpr double kProbeReturn = 1e-6;   // rad (m): a hundredth of the kick

void CheckOptions(const KinematicChain& chain, const VectorJ& seed, const IkOptions& o) {
  const auto fail = [](const std::string& what) {
    throw std::invalid_argument("SolveIk: " + what);
  };
  if (seed.size() != chain.num_joints()) {
    fail("seed has " + std::to_string(seed.size()) + " entries, expected " +
         std::to_string(chain.num_joints()));
  }
  if (o.max_iterations <= 0) fail("max_iterations must be > 0");
  if (!(o.position_tolerance_m > 0)) fail("position_tolerance_m must be > 0");
  if (!(o.direction_tolerance_rad > 0)) fail("direction_tolerance_rad must be > 0");
  if (!(o.damping > 0)) fail("damping must be > 0");
  if (!(o.limit_margin_rad >= 0)) fail("limit_margin_rad must be >= 0");
  if (!(o.posture_gain >= 0)) fail("posture_gain must be >= 0");
  for (const ChainJoint& joint : chain.joints()) {
    if (joint.lower + o.limit_margin_rad > joint.upper - o.limit_margin_rad) {
      fail("limit_margin_rad leaves no range for joint '" + joint.name + "'");
    }
  }
}

// Any unit vector perpendicular to unit vector a.
Eigen::Vector3d Perpendicular(const Eigen::Vector3d& a) {
  const Eigen::Vector3d helper =
      std::abs(a.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return a.cross(helper).normalized();
}

// The matrices and decompositions of the iterations, sized on the first one and reused after
// (the same Eigen types and expressions as temporaries would be, so the same arithmetic).
struct StepWorkspace {
  Eigen::MatrixXd A_free;  // the task Jacobian with the locked joints' columns zeroed
  Eigen::LDLT<Eigen::MatrixXd> ldlt;
  Eigen::VectorXd y;  // (A A^T + lambda^2 I)^-1 e
  Eigen::JacobiSVD<Eigen::MatrixXd> svd;
  Eigen::VectorXd free_pull;
};

// One damped least-squares step for the task A dq = e (rows x n), with a posture pull projected
// into the task's null space: dq = A# e + N k pull, A# = A^T (A A^T + lambda^2 I)^-1, into *dq.
// N is the exact projector onto null(A) (from the SVD), not I - A# A: the damped one leaks the
// posture pull into the task and leaves a steady-state error of the order of lambda^2. The thin
// V suffices: the projection uses only the columns of nonzero singular values.
// Locked joints get no posture pull (their columns of A are already zero).
void DampedStep(const Eigen::MatrixXd& A, const Eigen::VectorXd& e, const VectorJ& pull,
                double lambda2, double posture_gain, const std::vector<bool>& locked,
                StepWorkspace* ws, Eigen::VectorXd* dq) {
  const Eigen::Index rows = A.rows(), n = A.cols();
  ws->ldlt.compute(A * A.transpose() + lambda2 * Eigen::MatrixXd::Identity(rows, rows));
  ws->y = ws->ldlt.solve(e);
  dq->noalias() = A.transpose() * ws->y;
  if (posture_gain > 0) {
    Eigen::VectorXd& free_pull = ws->free_pull;
    free_pull = posture_gain * pull;
    for (Eigen::Index i = 0; i < n; ++i) {
      if (locked[static_cast<std::size_t>(i)]) free_pull(i) = 0;
    }
    ws->svd.compute(A, Eigen::ComputeThinV);
    const Eigen::VectorXd& sigma = ws->svd.singularValues();
    // Remove the components along the row space of A (singular values above a relative floor).
    const double floor = 1e-9 * std::max(1.0, sigma.size() > 0 ? sigma(0) : 0.0);
    for (Eigen::Index k = 0; k < sigma.size(); ++k) {
      if (sigma(k) <= floor) break;
      const auto v_k = ws->svd.matrixV().col(k);
      free_pull -= v_k * v_k.dot(free_pull);
    }
    *dq += free_pull;
  }
}

// The configurations a solve has passed through, bit for bit. An iteration is a function of q
// alone (the target, the rest posture and the limits are fixed; the locks are found afresh), so
// once a configuration comes round again the solve cycles through configurations that have all
// missed the tolerances, and it never converges.
class VisitedConfigurations {
 public:
  explicit VisitedConfigurations(int capacity) {
    visited_.reserve(static_cast<std::size_t>(capacity));
    by_hash_.reserve(static_cast<std::size_t>(capacity));
  }
  // Whether q has been visited before; records it if not.
  bool Revisited(const VectorJ& q) {
    const std::size_t bytes = static_cast<std::size_t>(q.size()) * sizeof(double);
    std::uint64_t hash = 1469598103934665603ull;  // FNV-1a over q's bytes
    const auto* data = reinterpret_cast<const unsigned char*>(q.data());
    for (std::size_t i = 0; i < bytes; ++i) hash = (hash ^ data[i]) * 1099511628211ull;
    const auto [first, last] = by_hash_.equal_range(hash);
    for (auto it = first; it != last; ++it) {
      if (std::memcmp(visited_[it->second].data(), q.data(), bytes) == 0) return true;
    }
    by_hash_.emplace(hash, visited_.size());
    visited_.push_back(q);
    return false;
  }
  // Whether no joint has moved more than `motion` since `window` visits ago (false while fewer
  // than window + 1 configurations are recorded).
  bool Stalled(int window, double motion) const {
    const std::size_t w = static_cast<std::size_t>(window);
    if (visited_.size() <= w) return false;
    const VectorJ& now = visited_.back();
    const VectorJ& then = visited_[visited_.size() - 1 - w];
    return (now - then).cwiseAbs().maxCoeff() < motion;
  }

 private:
  std::vector<VectorJ> visited_;
  std::unordered_multimap<std::uint64_t, std::size_t> by_hash_;
};

// The angle from axis_W to direction_W (both unit), and in *e_d the rotation vector that turns
// the one onto the other.
double DirectionError(const Eigen::Vector3d& axis_W, const Eigen::Vector3d& direction_W,
                      Eigen::Vector3d* e_d) {
  const Eigen::Vector3d cross = axis_W.cross(direction_W);
  const double angle_rad = std::atan2(cross.norm(), axis_W.dot(direction_W));
  if (cross.norm() > 1e-12) {
    *e_d = cross.normalized() * angle_rad;
  } else if (angle_rad > 1.0) {  // anti-parallel: any perpendicular axis will do
    *e_d = Perpendicular(axis_W) * angle_rad;
  }
  return angle_rad;
}

// One damped step of the task (A, e) with the posture pull towards q_rest. A joint resting on its
// bound that the step would push further out is locked for this iteration (its column removed)
// and the step solved again; otherwise clamping would undo the same part of every step and the
// solver would stall against the limit. *locked is the workspace of the locks (n entries).
void StepWithinLimits(const Eigen::MatrixXd& A, const Eigen::VectorXd& e, const VectorJ& q,
                      const VectorJ& q_rest, const VectorJ& lower, const VectorJ& upper,
                      double lambda2, double posture_gain, std::vector<bool>* locked,
                      StepWorkspace* ws, Eigen::VectorXd* dq) {
  const int n = static_cast<int>(q.size());
  std::fill(locked->begin(), locked->end(), false);
  const VectorJ pull = q_rest - q;
  for (int pass = 0; pass <= n; ++pass) {
    ws->A_free = A;
    for (int i = 0; i < n; ++i) {
      if ((*locked)[static_cast<std::size_t>(i)]) ws->A_free.col(i).setZero();
    }
    DampedStep(ws->A_free, e, pull, lambda2, posture_gain, *locked, ws, dq);
    bool changed = false;
    for (int i = 0; i < n; ++i) {
      const bool pushes_out =
          (q(i) <= lower(i) && (*dq)(i) < 0) || (q(i) >= upper(i) && (*dq)(i) > 0);
      if (pushes_out && !(*locked)[static_cast<std::size_t>(i)]) {
        (*locked)[static_cast<std::size_t>(i)] = true;
        changed = true;
      }
    }
    if (!changed) break;
  }
}

}  // namespace

const char* IkStopName(IkStop stop) {
  switch (stop) {
    case IkStop::kSolved:
      return "solved";
    case IkStop::kIterationLimit:
      return "iteration-limit";
    case IkStop::kCycle:
      return "cycle";
    case IkStop::kStalled:
      return "stalled";
  }
  return "unknown";
}

std::optional<IkResult> SolveIk(const KinematicChain& chain, const Eigen::Isometry3d& X_WB,
                                const IkTarget& target, const VectorJ& seed,
                                const IkOptions& options, IkReport* report) {
  CheckOptions(chain, seed, options);
  const auto stop = [report](IkStop why, int iterations) {
    if (report != nullptr) *report = IkReport{why, iterations};
  };
  const int n = chain.num_joints();
  const bool with_direction = target.direction_W.has_value();
  Eigen::Vector3d direction_W = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d axis_E = target.axis_E.normalized();
  if (with_direction) direction_W = target.direction_W->normalized();

  VectorJ lower(n), upper(n);
  for (int i = 0; i < n; ++i) {
    lower(i) = chain.joints()[static_cast<std::size_t>(i)].lower + options.limit_margin_rad;
    upper(i) = chain.joints()[static_cast<std::size_t>(i)].upper - options.limit_margin_rad;
  }
  const VectorJ q_rest = seed.cwiseMax(lower).cwiseMin(upper);
  VectorJ q = q_rest;

  KinematicsData data(chain);
  Jacobian6 J(6, n);
  const int rows = with_direction ? 5 : 3;
  Eigen::MatrixXd A(rows, n);  // task Jacobian
  Eigen::VectorXd e(rows);     // task error
  const double lambda2 = options.damping * options.damping;
  std::vector<bool> locked(static_cast<std::size_t>(n), false);  // joints held at a bound
  Eigen::VectorXd dq(n);
  StepWorkspace workspace;
  VisitedConfigurations visited(options.max_iterations + 1);

  // One iteration from q: true if q is within the tolerances; else the step's result in *next.
  // A function of q alone, so the probe below can run it from elsewhere without disturbing the
  // solve.
  double e_p_norm = 0, direction_error_rad = 0;
  const auto iterate = [&](const VectorJ& q_now, VectorJ* next) {
    ForwardKinematics(chain, X_WB, q_now, &data);
    const Eigen::Vector3d e_p = target.p_WE - data.X_WE.translation();
    e_p_norm = e_p.norm();
    direction_error_rad = 0;
    Eigen::Vector3d e_d = Eigen::Vector3d::Zero();  // rotation vector taking axis_W to direction_W
    Eigen::Vector3d axis_W = Eigen::Vector3d::UnitZ();
    if (with_direction) {
      axis_W = data.X_WE.linear() * axis_E;
      direction_error_rad = DirectionError(axis_W, direction_W, &e_d);
    }
    if (e_p_norm < options.position_tolerance_m &&
        direction_error_rad < options.direction_tolerance_rad)
      return true;
    EndEffectorJacobian(chain, data, &J);
    A.topRows(3) = J.topRows(3);
    e.head(3) = e_p;
    if (with_direction) {
      // Only the two angular components perpendicular to the axis turn it; rotation about the
      // axis is left free (so it is part of the null space the posture term uses).
      const Eigen::Vector3d u1 = Perpendicular(axis_W);
      const Eigen::Vector3d u2 = axis_W.cross(u1);
      A.row(3) = u1.transpose() * J.bottomRows(3);
      A.row(4) = u2.transpose() * J.bottomRows(3);
      e(3) = u1.dot(e_d);
      e(4) = u2.dot(e_d);
    }
    StepWithinLimits(A, e, q_now, q_rest, lower, upper, lambda2, options.posture_gain, &locked,
                     &workspace, &dq);
    const double largest = dq.cwiseAbs().maxCoeff();
    if (largest > kMaxStep) dq *= kMaxStep / largest;
    *next = (q_now + dq).cwiseMax(lower).cwiseMin(upper);
    return false;
  };
  // The task error in tolerances: below 1 on both counts is solved.
  const auto error_in_tolerances = [&] {
    return std::max(e_p_norm / options.position_tolerance_m,
                    direction_error_rad / options.direction_tolerance_rad);
  };
  // Whether the solve leaves its stall at q, of task error `error`: from q with its joints that
  // are off their bounds pushed kProbeKick aside (rounding cannot move a joint clamped on its
  // bound, so neither does the kick), the iteration converges or gets kProbeDescent below
  // `error` within kProbeIterations. The probe's iterations are not the solve's: a solve that
  // leaves goes on as it would have.
  const auto leaves = [&](const VectorJ& q_stalled, double error) {
    VectorJ probe = q_stalled, probe_next(n);
    for (int i = 0; i < n; ++i) {
      if (q_stalled(i) > lower(i) && q_stalled(i) < upper(i))
        probe(i) += kProbeKick * std::sin(1.0 + 2.4 * i);  // a fixed direction, all joints in it
    }
    probe = probe.cwiseMax(lower).cwiseMin(upper);
    for (int k = 0; k < kProbeIterations; ++k) {
      if (iterate(probe, &probe_next)) return true;
      if (error_in_tolerances() < (1 - kProbeDescent) * error) return true;
      // Back within a hundredth of the kick: the stall's unstable directions, if any, would
      // have kept their share of it.
      if ((probe_next - q_stalled).cwiseAbs().maxCoeff() < kProbeReturn) return false;
      probe = probe_next;
    }
    return false;
  };

  VectorJ next(n);
  int probed_at = -kStallWindow;  // the last probe's iteration
  for (int iteration = 0;; ++iteration) {
    if (iterate(q, &next)) {
      stop(IkStop::kSolved, iteration);
      return IkResult{q, e_p_norm, direction_error_rad, iteration};
    }
    if (iteration == options.max_iterations) {
      stop(IkStop::kIterationLimit, iteration);
      return std::nullopt;
    }
    // A solve stuck against the limits often ends in a cycle (of 2 to 128 iterations in the
    // kitchen's failed pre-grasp seeds) or stalls at a stable fixed point: the answer is already
    // known to be none.
    if (visited.Revisited(q)) {
      stop(IkStop::kCycle, iteration);
      return std::nullopt;
    }
    if (iteration - probed_at >= kStallWindow && visited.Stalled(kStallWindow, kStallMotion)) {
      probed_at = iteration;
      if (!leaves(q, error_in_tolerances())) {
        stop(IkStop::kStalled, iteration);
        return std::nullopt;
      }
    }
    q = next;
  }
}

}  // namespace ajar::geometry
