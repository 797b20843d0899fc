#include "approach_motion.h"

#include <cmath>

#include "ajar/geometry/base_placement.h"

namespace ajar::sim {

using controller::VectorJ;
using robot::CommandMode;

namespace {

// The joint impedance lags its moving set-point, so each phase ends with the set-point held this
// long; the grasp closes only with the hand this near the handle; after it the arm settles this
// long before the set-point controller takes over.
constexpr double kApproachHold_s = 0.3;
constexpr double kGraspTolerance_m = 0.005;
constexpr double kGraspSettle_s = 0.2;
// The base follows its trajectory's velocity plus this gain on its pose error.
constexpr double kBaseGain_per_s = 5.0;

}  // namespace

ApproachMotion::ApproachMotion(physics::BulletWorld* sim, SimulatedRobot* robot,
                               EpisodeMetrics* metrics)
    : sim_(sim), robot_(robot), metrics_(metrics) {
  command_.mode = robot->servo() != nullptr ? CommandMode::kJointVelocity
                                            : CommandMode::kJointSetpoint;
}

bool ApproachMotion::Arm(const geometry::JointTrajectory& trajectory, double hold_s) {
  return Run(trajectory.duration_s() + hold_s, [&](double t_s) {
    trajectory.Evaluate(t_s, &q_d_, &qd_d_);
    return Eigen::Vector3d::Zero().eval();
  });
}

bool ApproachMotion::Base(const geometry::JointTrajectory& trajectory, double hold_s) {
  q_d_ = sim_->ReadArm().q;
  VectorJ pose_d, velocity_d;
  const bool done = Run(trajectory.duration_s() + hold_s, [&](double t_s) {
    trajectory.Evaluate(t_s, &pose_d, &velocity_d);
    Eigen::Vector3d error = Eigen::Vector3d(pose_d) - sim_->ReadBase().pose_W;
    error.z() = geometry::WrapAngle(error.z());
    return (Eigen::Vector3d(velocity_d) + kBaseGain_per_s * error).eval();
  });
  sim_->SetBaseVelocity(Eigen::Vector3d::Zero());
  return done;
}

// Steps for duration_s; before each step, set_point(t) (t the time after it) sets q_d_ and
// returns the base velocity.
template <typename SetPoint>
bool ApproachMotion::Run(double duration_s, SetPoint&& set_point) {
  const double dt = sim_->time_step_s();
  const auto steps = static_cast<long>(std::ceil(duration_s / dt));
  for (long k = 1; k <= steps; ++k) {
    const Eigen::Vector3d base_velocity_W = set_point(static_cast<double>(k) * dt);
    const physics::ArmReading arm = sim_->ReadArm();
    if (command_.mode == CommandMode::kJointVelocity) {
      command_.qdot_rad_per_s = (q_d_ - robot_->servo()->q_ref()) / dt;
      command_.base_velocity_W = base_velocity_W;
    } else {
      command_.q_d_rad = q_d_;
      // A set-point command carries no base velocity: a torque-controlled arm's platform takes
      // the base's directly.
      if (robot_->has_platform()) sim_->SetBaseVelocity(base_velocity_W);
    }
    robot_->Step(command_, arm.q, arm.qdot, robot_->X_WB());
    if (metrics_->RecordContacts(sim_->Contacts(), dt)) return false;
  }
  return true;
}

std::string ExecuteApproach(physics::BulletWorld* sim, const geometry::KinematicChain& chain,
                            const geometry::ApproachPlan& plan, ApproachMotion* motion,
                            const Eigen::Isometry3d& X_WB, int mechanism_index) {
  if (!motion->Arm(plan.transit, kApproachHold_s)) return "approach-collision";
  sim->OpenHandAround(mechanism_index);
  if (!motion->Arm(plan.grasp, kApproachHold_s)) return "approach-collision";
  geometry::KinematicsData data(chain);
  geometry::ForwardKinematics(chain, X_WB, sim->ReadArm().q, &data);
  const double miss_m =
      (data.X_WE.translation() - sim->ReadMechanism(mechanism_index).p_WH).norm();
  if (miss_m > kGraspTolerance_m) return "approach-missed";
  sim->Grasp(mechanism_index);
  const geometry::JointTrajectory hold = geometry::JointTrajectory::RestToRest(
      {plan.grasp.waypoints().back()}, chain.velocity_limits(), chain.velocity_limits());
  if (!motion->Arm(hold, kGraspSettle_s)) return "approach-collision";
  return "";
}

}  // namespace ajar::sim
