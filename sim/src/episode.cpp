#include "ajar/sim/episode.h"

#include <chrono>
#include <cmath>

#include "ajar/geometry/inverse_kinematics.h"
#include "ajar/geometry/kinematic_chain.h"
#include "ajar/sim/bullet_world.h"
#include "ajar/sim/setpoint_robot_controller.h"
#include "ajar/sim/start_grasp.h"
#include "ajar/sim/world_file.h"

namespace ajar::sim {
namespace {

constexpr double kForceSettleTime_s = 0.02;   // peak force and perp ratio ignore the first 20 ms
constexpr double kEstimateTravel_m = 0.02;    // estimate error counts after 2 cm of handle travel
constexpr double kMinForceForRatio_N = 1.0;   // below this the force direction is noise
constexpr double kMaxGraspError_m = 0.05;     // a grasp this far apart has failed numerically

}  // namespace

EpisodeResult RunEpisode(const WorldSpec& world, int mechanism_index, const EpisodeOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  const MechanismSpec& mech = world.mechanisms.at(mechanism_index);
  EpisodeResult result;
  result.world = world.path;
  result.mechanism = mech.name;
  result.controller = ToString(options.controller);
  result.target = mech.target;
  result.opening_unit = mech.rotates() ? "rad" : "m";

  const geometry::KinematicChain chain = LoadRobotChain(world);
  const int n = chain.num_joints();
  const VectorJ seed = StartGraspSeed(chain, world.robot, mech.p_WH);
  const auto start = SolveStartGrasp(chain, world.robot, mech.p_WH, seed);
  if (!start) {
    result.reason = "no-ik";
    result.wall_time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    return result;
  }

  BulletWorld sim(world.gravity_W, world.time_step_s);
  sim.AddArm(chain, world.robot.X_WB, start->q);
  for (const auto& furniture : world.furniture) sim.AddFurniture(furniture);
  for (const auto& m : world.mechanisms) sim.AddMechanism(m);
  sim.Grasp(mechanism_index);

  SetpointRobotController controller(options.controller, world.params, chain, world.robot.X_WB,
                                     world.gravity_W, world.time_step_s);
  RobotState state;
  {
    const ArmReading reading = sim.ReadArm();
    state.q = reading.q;
    state.qdot = reading.qdot;
  }
  TaskHint hint;
  hint.initial_direction_W = mech.initial_direction_W;
  controller.Start(state, hint);

  VectorJ tau(n);
  const controller::JointLimits limits = chain.limits();
  const auto limit_margin_rad = [&limits](const VectorJ& q) {
    return std::min((q - limits.lower).minCoeff(), (limits.upper - q).minCoeff());
  };
  double min_limit_margin_rad = limit_margin_rad(state.q);
  MechanismState truth = sim.ReadMechanism(mechanism_index);
  Eigen::Vector3d p_WH_prev = truth.p_WH;
  double perp_sum = 0;
  long perp_count = 0;
  const long max_steps = static_cast<long>(std::ceil(mech.time_limit_s / world.time_step_s));
  result.reason = "time-limit";
  for (long step = 0; step < max_steps; ++step) {
    controller.Update(state, &tau);
    if (!tau.allFinite()) {
      result.reason = "diverged: non-finite joint torque";
      break;
    }
    sim.SetArmTorques(tau);
    sim.Step();
    ++result.steps;
    const ArmReading reading = sim.ReadArm();
    state.time_s = sim.time_s();
    state.q = reading.q;
    state.qdot = reading.qdot;
    truth = sim.ReadMechanism(mechanism_index);
    const Eigen::Vector3d f_WH = sim.GraspForce_W();

    if (!state.q.allFinite() || !state.qdot.allFinite() || !std::isfinite(truth.q)) {
      result.reason = "diverged: non-finite state";
      break;
    }
    min_limit_margin_rad = std::min(min_limit_margin_rad, limit_margin_rad(state.q));
    const double grasp_error_m = sim.GraspError_m();
    result.max_grasp_error_m = std::max(result.max_grasp_error_m, grasp_error_m);
    if (grasp_error_m > kMaxGraspError_m) {
      result.reason = "diverged: grasp drift";
      break;
    }
    const std::vector<ContactReport> contacts = sim.Contacts();
    if (!contacts.empty()) {
      result.arm_contact_time_s += world.time_step_s;
      if (result.first_contact.empty())
        result.first_contact = contacts.front().body_a + " ~ " + contacts.front().body_b;
      for (const ContactReport& contact : contacts)
        result.max_contact_force_N = std::max(result.max_contact_force_N, contact.normal_force_N);
    }
    result.handle_travel_m += (truth.p_WH - p_WH_prev).norm();
    p_WH_prev = truth.p_WH;
    const double force = f_WH.norm();
    if (state.time_s > kForceSettleTime_s) {
      result.peak_force_N = std::max(result.peak_force_N, force);
      if (force > kMinForceForRatio_N) {
        const Eigen::Vector3d f_perp = f_WH - f_WH.dot(truth.tangent_W) * truth.tangent_W;
        perp_sum += f_perp.norm() / force;
        ++perp_count;
      }
    }
    const ControllerTelemetry& telemetry = controller.telemetry();
    if (result.handle_travel_m >= kEstimateTravel_m) {
      const double cosine = std::clamp(telemetry.d_hat_W.dot(truth.tangent_W), -1.0, 1.0);
      result.max_estimate_error_deg =
          std::max(result.max_estimate_error_deg, std::acos(cosine) * 180.0 / M_PI);
    }
    if (options.observer) {
      StepSample sample;
      sample.time_s = state.time_s;
      sample.opening = truth.q;
      sample.f_WH = f_WH;
      sample.tangent_W = truth.tangent_W;
      sample.p_WH = truth.p_WH;
      sample.state = &state;
      sample.telemetry = &telemetry;
      options.observer(sample);
    }
    if (truth.q >= mech.target) {
      result.success = true;
      result.reason = "target-reached";
      break;
    }
  }
  result.min_joint_limit_margin_deg = min_limit_margin_rad * 180.0 / M_PI;
  result.opening = truth.q;
  result.time_s = sim.time_s();
  result.sim_time_s = sim.time_s();
  result.perp_force_ratio = perp_count > 0 ? perp_sum / static_cast<double>(perp_count) : 0.0;
  result.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace ajar::sim
