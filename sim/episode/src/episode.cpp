#include "ajar/sim/episode.h"

#include <chrono>
#include <cmath>
#include <memory>

#include "ajar/config/world_file.h"
#include "ajar/geometry/approach_planner.h"
#include "ajar/geometry/base_zone.h"
#include "ajar/geometry/inverse_kinematics.h"
#include "ajar/geometry/kinematic_chain.h"
#include "ajar/physics/bullet_world.h"
#include "ajar/physics/sensor_faults.h"
#include "ajar/robot/builtin_controllers.h"
#include "ajar/robot/joint_layers.h"
#include "ajar/robot/mobile_robot_controller.h"
#include "ajar/robot/robot_model.h"
#include "ajar/robot/setpoint_robot_controller.h"
#include "ajar/robot/start_grasp.h"
#include "ajar/sim/approach.h"
#include "ajar/sim/world_model.h"

namespace ajar::sim {

using controller::VectorJ;
using config::MechanismSpec;
using config::WorldSpec;
using physics::ArmReading;
using physics::BaseReading;
using physics::BulletWorld;
using physics::ContactReport;
using physics::FaultySensors;
using physics::MechanismState;
using physics::WrenchReading;
using robot::Actuation;
using robot::BuiltinController;
using robot::CommandMode;
using robot::ControllerContext;
using robot::ControllerFactory;
using robot::ControllerKind;
using robot::ControllerTelemetry;
using robot::DefaultController;
using robot::JointImpedanceLayer;
using robot::JointServo;
using robot::LoadRobotChain;
using robot::LoadRobotPlatform;
using robot::LoadWristSensor;
using robot::RobotCommand;
using robot::RobotController;
using robot::RobotSpec;
using robot::RobotState;
using robot::RobotTakes;
using robot::SolveStartGrasp;
using robot::StartGraspSeed;
using robot::TaskHint;

namespace {

constexpr double kForceSettleTime_s = 0.02;   // peak force and perp ratio ignore the first 20 ms
constexpr double kEstimateTravel_m = 0.02;    // estimate error counts after 2 cm of handle travel
constexpr double kMinForceForRatio_N = 1.0;   // below this the force direction is noise
constexpr double kMaxGraspError_m = 0.05;     // a grasp this far apart has failed numerically
constexpr int kMaxSpeedFactor = 3;             // joint speed beyond this times its limit: diverged
// The approach from home: the joint impedance lags its moving set-point, so each phase ends with
// the set-point held this long; the grasp closes only with the hand this near the handle; after
// it the arm settles this long before the set-point controller takes over.
constexpr double kApproachHold_s = 0.3;
constexpr double kGraspTolerance_m = 0.005;
constexpr double kGraspSettle_s = 0.2;
// A mobile robot's base, at the end of its drive, settles this long before the arm plans.
constexpr double kBaseSettle_s = 0.5;

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

// The robot's side of an episode: its model, its low-level servo and its controller.
struct Robot {
  geometry::KinematicChain chain;
  std::optional<geometry::PlatformModel> platform;
  std::optional<geometry::Payload> sensor;
  std::unique_ptr<JointServo> servo;                   // a velocity-controlled arm's
  std::unique_ptr<JointImpedanceLayer> impedance;      // a torque-controlled arm's
  std::unique_ptr<RobotController> controller;
};

// Ground truth of the platform and the arm's distances to it (the robot's geometry at the true
// configuration: the simulator's bodies are built from the same model).
class BaseMetrics {
 public:
  BaseMetrics(const geometry::KinematicChain& chain, const geometry::PlatformModel& platform,
              const geometry::BaseZoneParams& zone)
      : chain_(chain),
        platform_(platform),
        zone_(chain, platform, zone),
        body_(chain, platform, BodyOnly(zone)),
        data_(chain),
        distances_(static_cast<std::size_t>(std::max(zone_.num_links(), body_.num_links()))) {}

  void Observe(const Eigen::Isometry3d& X_WP, const VectorJ& q, EpisodeResult* result) {
    geometry::ForwardKinematics(chain_, X_WP * platform_.X_PA, q, &data_);
    const auto smallest = [&](const geometry::BaseZone& zone) {
      const int count = zone.Distances(data_, X_WP, distances_.data());
      double d = std::numeric_limits<double>::infinity();
      for (int i = 0; i < count; ++i) d = std::min(d, distances_[i].distance_m);
      return d;
    };
    const double zone_m = smallest(zone_);
    // The zone holds the platform, so no link is nearer the platform than the zone: a step whose
    // zone distance is no smaller than the closest approach to the platform so far cannot set a
    // new one, and its platform distance is not computed (the minimum stays exact).
    if (first_ || zone_m < result->min_arm_base_distance_m) {
      const double body_m = smallest(body_);
      result->min_arm_base_distance_m = first_ ? body_m : std::min(result->min_arm_base_distance_m, body_m);
    }
    if (first_) {
      result->min_arm_zone_distance_m = zone_m;
    } else {
      result->min_arm_zone_distance_m = std::min(result->min_arm_zone_distance_m, zone_m);
      result->base_travel_m += (X_WP.translation() - last_.translation()).norm();
      const Eigen::AngleAxisd turn(last_.linear().transpose() * X_WP.linear());
      result->base_rotation_deg += std::abs(turn.angle()) * 180.0 / M_PI;
    }
    first_ = false;
    last_ = X_WP;
  }

 private:
  // The platform's own boxes: a box zone with no margin, no higher than the platform.
  static geometry::BaseZoneParams BodyOnly(geometry::BaseZoneParams zone) {
    zone.shape = geometry::BaseZoneParams::Shape::kBox;
    zone.margin_m = 0;
    zone.height_m = 0;
    return zone;
  }

  const geometry::KinematicChain& chain_;
  const geometry::PlatformModel& platform_;
  geometry::BaseZone zone_;
  geometry::BaseZone body_;
  geometry::KinematicsData data_;
  std::vector<geometry::ZoneDistance> distances_;
  Eigen::Isometry3d last_ = Eigen::Isometry3d::Identity();
  bool first_ = true;
};

// Adds one step's contacts of the robot (`contacts`, after a step of dt_s) to the result's contact
// metrics; whether there were any.
bool RecordContacts(const std::vector<ContactReport>& contacts, double dt_s, EpisodeResult* result) {
  if (contacts.empty()) return false;
  result->arm_contact_time_s += dt_s;
  if (result->first_contact.empty())
    result->first_contact = contacts.front().body_a + " ~ " + contacts.front().body_b;
  bool base_touched = false;
  for (const ContactReport& contact : contacts) {
    result->max_contact_force_N = std::max(result->max_contact_force_N, contact.normal_force_N);
    const bool base =
        contact.body_a.rfind("base/", 0) == 0 || contact.body_b.rfind("base/", 0) == 0;
    if (base && result->first_base_contact.empty())
      result->first_base_contact = contact.body_a + " ~ " + contact.body_b;
    base_touched = base_touched || base;
  }
  if (base_touched) result->base_contact_time_s += dt_s;
  return true;
}

// The approach's motions in Bullet, on the robot's own encoders and odometry: the arm under its
// low-level layer (a torque-controlled arm's joint impedance at the set-point; a velocity-
// controlled arm's stiff servo, its reference moved onto the set-point step by step), the
// platform's drives under the base trajectory's velocity plus a pose feedback of kBaseGain_per_s.
// A motion stops at the first contact of the robot (recorded in `result`) and returns false.
class ApproachMotion {
 public:
  ApproachMotion(BulletWorld* sim, const Robot& robot, const Eigen::Isometry3d& X_WB,
                 const VectorJ& motor_limit_Nm, EpisodeResult* result)
      : sim_(sim), robot_(robot), X_WB_(X_WB), motor_limit_Nm_(motor_limit_Nm), result_(result) {}

  // Follows `trajectory` (joint space) and then holds its end for hold_s; the base stands.
  bool Arm(const geometry::JointTrajectory& trajectory, double hold_s) {
    return Run(trajectory.duration_s() + hold_s, [&](double t_s) {
      trajectory.Evaluate(t_s, &q_d_, &qd_d_);
      return Eigen::Vector3d::Zero().eval();
    });
  }

  // Drives the base along `trajectory` (planar poses) and holds its end for hold_s; the arm holds
  // its posture.
  bool Base(const geometry::JointTrajectory& trajectory, double hold_s) {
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

 private:
  static constexpr double kBaseGain_per_s = 5.0;

  // Steps for duration_s; before each step, set_point(t) (t the time after it) sets q_d_ and
  // returns the base velocity.
  template <typename SetPoint>
  bool Run(double duration_s, SetPoint&& set_point) {
    const double dt = sim_->time_step_s();
    const auto steps = static_cast<long>(std::ceil(duration_s / dt));
    for (long k = 1; k <= steps; ++k) {
      const Eigen::Vector3d base_velocity_W = set_point(static_cast<double>(k) * dt);
      const ArmReading arm = sim_->ReadArm();
      const Eigen::Isometry3d X_WB =
          robot_.platform ? sim_->PlatformPose() * robot_.platform->X_PA : X_WB_;
      VectorJ tau_Nm;
      if (robot_.impedance) {
        tau_Nm = robot_.impedance->Update(arm.q, arm.qdot, q_d_, X_WB);
      } else {
        const VectorJ qdot_cmd = (q_d_ - robot_.servo->q_ref()) / dt;
        tau_Nm = robot_.servo->Update(arm.q, arm.qdot, qdot_cmd, X_WB);
      }
      if (robot_.platform) sim_->SetBaseVelocity(base_velocity_W);
      sim_->SetArmTorques(tau_Nm.cwiseMax(-motor_limit_Nm_).cwiseMin(motor_limit_Nm_));
      sim_->Step();
      ++result_->steps;
      if (RecordContacts(sim_->Contacts(), dt, result_)) return false;
    }
    return true;
  }

  BulletWorld* sim_;
  const Robot& robot_;
  Eigen::Isometry3d X_WB_;
  VectorJ motor_limit_Nm_;
  EpisodeResult* result_;
  VectorJ q_d_, qd_d_;
};

// Executes a planned arm approach: the transit, the hand opened around the target's handle, the
// grasp line, the grasp closed when the hand is within kGraspTolerance_m of the handle, a
// settle. "" when the hand holds the handle, else the episode's reason.
std::string ExecuteApproach(BulletWorld* sim, const geometry::KinematicChain& chain,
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

// Why `command` breaks the controller contract for a robot of `actuation` with n joints, or
// nullptr. Static strings only: it runs every cycle and allocates nothing.
const char* CommandProblem(const RobotCommand& command, Actuation actuation, int n) {
  const VectorJ* joints = nullptr;
  switch (command.mode) {
    case CommandMode::kJointTorque:
      if (!RobotTakes(actuation, command.mode)) return "this robot does not take joint torques";
      if (command.tau_Nm.size() != n) return "joint torque command of the wrong size (tau_Nm)";
      joints = &command.tau_Nm;
      break;
    case CommandMode::kJointSetpoint:
      if (!RobotTakes(actuation, command.mode)) return "this robot does not take joint set-points";
      if (command.q_d_rad.size() != n) return "joint set-point command of the wrong size (q_d_rad)";
      joints = &command.q_d_rad;
      break;
    case CommandMode::kJointVelocity:
      if (!RobotTakes(actuation, command.mode)) return "this robot does not take joint velocities";
      if (command.qdot_rad_per_s.size() != n)
        return "joint velocity command of the wrong size (qdot_rad_per_s)";
      if (!command.base_velocity_W.allFinite()) return "non-finite base velocity command";
      joints = &command.qdot_rad_per_s;
      break;
    default:
      return "unknown command mode";
  }
  if (!joints->allFinite()) return "non-finite joint command";
  return nullptr;
}

// Runs a set-up step of the controller (`what`: "make" or "Start()"); what it throws is the
// controller's failure ("" when it did not throw). A ConfigError is thrown on: the robot cannot run
// this controller at all, unusable input rather than a failed episode.
std::string ControllerFailure(const char* what, const std::function<void()>& step) {
  try {
    step();
    return "";
  } catch (const ConfigError&) {
    throw;
  } catch (const std::exception& error) {
    return std::string(what) + " threw: " + error.what();
  } catch (...) {
    return std::string(what) + " threw a non-standard exception";
  }
}

}  // namespace

const char* ToString(EpisodeStart start) {
  switch (start) {
    case EpisodeStart::kGrasped: return "grasped";
    case EpisodeStart::kHome: return "home";
  }
  return "?";
}

std::optional<EpisodeStart> EpisodeStartFromString(const std::string& name) {
  if (name == "grasped") return EpisodeStart::kGrasped;
  if (name == "home") return EpisodeStart::kHome;
  return std::nullopt;
}

std::string ControllerMismatch(const WorldSpec& world, ControllerKind kind) {
  const RobotSpec& robot = world.robot;
  const bool mobile_ready = robot.actuation == Actuation::kVelocity && robot.mobile_base &&
                            !robot.ft_sensor_link.empty();
  if (kind == ControllerKind::kCartesian && !mobile_ready)
    return "controller 'cartesian' needs a velocity-controlled robot on a mobile base with a wrist "
           "force/torque sensor (model ur5_mobile)";
  if (kind != ControllerKind::kCartesian && robot.actuation != Actuation::kTorque)
    return std::string("controller '") + ToString(kind) +
           "' needs a torque-controlled robot (model lwr4); this robot takes joint velocities: use "
           "'cartesian'";
  if (kind == ControllerKind::kCartesian && !world.params.mobile)
    return "controller 'cartesian' needs the parameter file's 'mobile' section (" +
           world.params_path + ")";
  return "";
}

ControllerFactory EpisodeController(const WorldSpec& world, int mechanism_index,
                                    const EpisodeOptions& options) {
  if (options.custom_controller) {
    const ControllerFactory& custom = *options.custom_controller;
    if (options.controller)
      throw ConfigError(std::string("EpisodeOptions: both the built-in controller '") +
                        ToString(*options.controller) + "' and the custom controller '" +
                        custom.name + "' asked for: give one");
    if (custom.name.empty() || !custom.make)
      throw ConfigError("EpisodeOptions::custom_controller needs a name and a make function");
    return custom;
  }
  const ControllerKind kind =
      options.controller.value_or(DefaultController(world.RobotForTask(mechanism_index)));
  if (const std::string mismatch = ControllerMismatch(world, kind); !mismatch.empty())
    throw ConfigError(world.path + ": " + mismatch);
  return BuiltinController(kind, world.params);
}

EpisodeResult RunEpisode(const WorldSpec& world, int mechanism_index, const EpisodeOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  const MechanismSpec& mech = world.mechanisms.at(mechanism_index);
  const bool from_home = options.start == EpisodeStart::kHome;
  // Where the robot starts: a mobile robot from home where the world file puts it (it drives to
  // its placement), else where it stands for this task.
  const RobotSpec spec = from_home && world.robot.mobile_base ? world.robot
                                                               : world.RobotForTask(mechanism_index);
  const ControllerFactory factory = EpisodeController(world, mechanism_index, options);
  EpisodeResult result;
  result.world = world.path;
  result.mechanism = mech.name;
  result.controller = factory.name;
  result.target = mech.target;
  result.opening_unit = mech.rotates() ? "rad" : "m";

  Robot robot{LoadRobotChain(world.robot), std::nullopt, std::nullopt, nullptr, nullptr, nullptr};
  const geometry::KinematicChain& chain = robot.chain;
  const int n = chain.num_joints();
  if (spec.mobile_base) robot.platform = LoadRobotPlatform(world.robot);
  VectorJ q_start(n);
  // The approach's plans are the robot's own: its model of the world (mechanisms closed), never
  // Bullet's. A stationary arm plans all of it now; a mobile robot places its base now and plans
  // its arm once the base has arrived, from where it stopped.
  std::optional<geometry::CollisionWorld> model;
  geometry::ApproachPlan plan;
  BasePlan base_plan;
  const std::uint64_t plan_seed = options.seed;  // folded into the planners' 32 bits there
  const auto planning_failed = [&](geometry::ApproachStatus status) {
    result.reason = status == geometry::ApproachStatus::kNoIk ? "no-ik" : "no-path";
    result.wall_time_s = Seconds(wall_start);
    return result;
  };
  // The robot's map: what the approach plans in and a mobile base keeps its platform from.
  if (from_home || spec.mobile_base) model.emplace(BuildCollisionWorld(world));
  if (from_home) {
    q_start = RobotHome(world);
    result.approached = true;
    if (robot.platform) {
      base_plan = PlanBase(world, chain, *robot.platform, *model, mech, q_start, plan_seed);
      result.plan_time_ms = base_plan.plan_time_ms;
      result.path_clearance_m = base_plan.clearance_m;
      if (base_plan.status != geometry::ApproachStatus::kSolved)
        return planning_failed(base_plan.status);
    } else {
      plan = geometry::PlanApproach(chain, spec.X_WB, *model,
                                    StartApproachRequest(world, chain, *model, mech, q_start),
                                    StartApproachOptions(WorldApproachParams(world), plan_seed));
      result.plan_time_ms = plan.plan_time_ms;
      result.path_clearance_m = plan.path_clearance_m;
      if (plan.status != geometry::ApproachStatus::kSolved) return planning_failed(plan.status);
    }
  } else {
    const VectorJ seed = StartGraspSeed(chain, spec, mech.p_WH);
    const auto start = SolveStartGrasp(chain, spec, mech.p_WH, seed);
    if (!start) {
      result.reason = "no-ik";
      result.wall_time_s = Seconds(wall_start);
      return result;
    }
    q_start = start->q;
  }
  if (!spec.ft_sensor_link.empty()) robot.sensor = LoadWristSensor(world.robot, chain);

  BulletWorld sim(world.gravity_W, world.time_step_s);
  if (robot.platform) {
    sim.AddMobileArm(chain, *robot.platform, *spec.mobile_base, q_start);
  } else {
    sim.AddArm(chain, spec.X_WB, q_start);
  }
  if (robot.sensor) sim.AddWristSensor(*robot.sensor);
  for (const auto& furniture : world.furniture) sim.AddFurniture(furniture);
  for (const auto& m : world.mechanisms) sim.AddMechanism(m);
  if (!from_home) sim.Grasp(mechanism_index);

  const ControllerContext context{chain,
                                  spec.actuation,
                                  chain.limits(),
                                  chain.velocity_limits(),
                                  chain.effort_limits(),
                                  world.time_step_s,
                                  spec.X_WB,
                                  world.gravity_W,
                                  robot.sensor ? &*robot.sensor : nullptr,
                                  robot.platform ? &*robot.platform : nullptr,
                                  spec.mobile_base ? &*spec.mobile_base : nullptr,
                                  TaskHint{mech.initial_direction_W},
                                  model ? &*model : nullptr};
  std::string failure =
      ControllerFailure("make", [&] { robot.controller = factory.make(context); });
  if (failure.empty() && !robot.controller) failure = "make returned no controller";
  if (!failure.empty()) {
    result.reason = "controller-error: " + failure;
    result.wall_time_s = Seconds(wall_start);
    return result;
  }
  if (spec.actuation == Actuation::kVelocity)
    robot.servo = std::make_unique<JointServo>(chain, spec.servo, world.gravity_W,
                                               world.time_step_s);
  else
    robot.impedance = std::make_unique<JointImpedanceLayer>(chain, world.params, world.gravity_W);
  const VectorJ motor_limit_Nm = world.params.faults.torque_limit_scale * chain.effort_limits();
  if (from_home) {
    if (robot.servo) robot.servo->Reset(q_start);
    ApproachMotion motion(&sim, robot, spec.X_WB, motor_limit_Nm, &result);
    const auto approach_ended = [&](const std::string& reason) {
      result.reason = reason;
      result.approach_time_s = sim.time_s();
      result.opening = sim.ReadMechanism(mechanism_index).q;
      result.sim_time_s = sim.time_s();
      result.wall_time_s = Seconds(wall_start);
      return result;
    };
    Eigen::Isometry3d X_WB_grasp = spec.X_WB;
    if (robot.platform) {
      if (!motion.Base(base_plan.trajectory, kBaseSettle_s)) return approach_ended("approach-collision");
      const Eigen::Vector3d pose_W = sim.ReadBase().pose_W;
      plan = PlanMobileArm(world, chain, *robot.platform, *model, mech, pose_W, sim.ReadArm().q,
                           plan_seed);
      result.plan_time_ms += plan.plan_time_ms;
      if (plan.status != geometry::ApproachStatus::kSolved)
        return approach_ended(plan.status == geometry::ApproachStatus::kNoIk ? "no-ik" : "no-path");
      result.path_clearance_m = std::min(result.path_clearance_m, plan.path_clearance_m);
      X_WB_grasp = sim.PlatformPose() * robot.platform->X_PA;
    }
    const std::string failed =
        ExecuteApproach(&sim, chain, plan, &motion, X_WB_grasp, mechanism_index);
    if (!failed.empty()) return approach_ended(failed);
    result.approach_time_s = sim.time_s();
  }
  // The set-point controller takes over here: its clock and the episode's metrics start now.
  const double handover_s = sim.time_s();
  std::optional<BaseMetrics> base_metrics;
  if (robot.platform && world.params.mobile)
    base_metrics.emplace(chain, *robot.platform, world.params.mobile->zone);
  result.has_base = robot.platform.has_value();

  // The robot's sensors, read after every step: `state` is the truth (metrics, the servo's own
  // encoders), `seen` what the controller gets through the faults (sensor_faults.h).
  RobotState state;
  FaultySensors faults(world.params.faults, options.seed);
  const bool faulty = world.params.faults.any();
  const RobotState* seen = &state;
  Eigen::Isometry3d X_WB = spec.X_WB;  // the arm base now (it moves with a platform)
  Eigen::Isometry3d X_WP = Eigen::Isometry3d::Identity();
  const auto read_sensors = [&]() {
    const ArmReading reading = sim.ReadArm();
    state.time_s = sim.time_s() - handover_s;
    state.q = reading.q;
    state.qdot = reading.qdot;
    if (robot.sensor) {
      const WrenchReading wrench = sim.ReadWrench();
      state.has_wrench = true;
      state.f_S = wrench.f_S;
      state.m_S = wrench.m_S;
    }
    if (robot.platform) {
      const BaseReading base = sim.ReadBase();
      state.has_base = true;
      state.base_pose_W = base.pose_W;
      state.base_velocity_W = base.velocity_W;
      X_WP = sim.PlatformPose();
      X_WB = X_WP * robot.platform->X_PA;
    }
  };
  read_sensors();
  if (faulty) seen = &faults.Measure(state);
  failure = ControllerFailure("Start()", [&] { robot.controller->Start(*seen, context.hint); });
  if (!failure.empty()) {
    result.reason = "controller-error: " + failure;
    result.wall_time_s = Seconds(wall_start);
    return result;
  }
  if (robot.servo) robot.servo->Reset(state.q);

  RobotCommand command;
  command.tau_Nm = VectorJ::Zero(n);
  command.q_d_rad = state.q;
  command.qdot_rad_per_s = VectorJ::Zero(n);
  const controller::JointLimits limits = chain.limits();
  const VectorJ speed_limit = chain.velocity_limits();
  const auto limit_margin_rad = [&limits](const VectorJ& q) {
    return std::min((q - limits.lower).minCoeff(), (limits.upper - q).minCoeff());
  };
  double min_limit_margin_rad = limit_margin_rad(state.q);
  if (base_metrics) base_metrics->Observe(X_WP, state.q, &result);
  MechanismState truth = sim.ReadMechanism(mechanism_index);
  Eigen::Vector3d p_WH_prev = truth.p_WH;
  double perp_sum = 0;
  long perp_count = 0;
  const long max_steps = static_cast<long>(std::ceil(mech.time_limit_s / world.time_step_s));
  result.reason = "time-limit";
  for (long step = 0; step < max_steps; ++step) {
    robot.controller->Update(*seen, &command);
    // A command that breaks the contract (robot_controller.h) never reaches the robot.
    if (const char* problem = CommandProblem(command, spec.actuation, n); problem != nullptr) {
      result.reason = std::string("controller-error: ") + problem;
      break;
    }
    // The robot's low-level layer turns the command into motor torques, on its own encoders.
    VectorJ tau_Nm(n);
    switch (command.mode) {
      case CommandMode::kJointTorque:
        tau_Nm = command.tau_Nm;
        break;
      case CommandMode::kJointSetpoint:
        tau_Nm = robot.impedance->Update(state.q, state.qdot, command.q_d_rad, X_WB);
        break;
      case CommandMode::kJointVelocity:
        tau_Nm = robot.servo->Update(state.q, state.qdot, command.qdot_rad_per_s, X_WB);
        sim.SetBaseVelocity(command.base_velocity_W);
        break;
    }
    // The motors deliver what they can (SensorFaults::torque_limit_scale of the model's limits).
    sim.SetArmTorques(tau_Nm.cwiseMax(-motor_limit_Nm).cwiseMin(motor_limit_Nm));
    sim.Step();
    ++result.steps;
    read_sensors();
    if (faulty) seen = &faults.Measure(state);
    truth = sim.ReadMechanism(mechanism_index);
    const Eigen::Vector3d f_WH = sim.GraspForce_W();

    if (!state.q.allFinite() || !state.qdot.allFinite() || !std::isfinite(truth.q)) {
      result.reason = "diverged: non-finite state";
      break;
    }
    // A joint far beyond its speed limit has been flung by the solver, not driven by a motor.
    if ((state.qdot.cwiseAbs() - kMaxSpeedFactor * speed_limit).maxCoeff() > 0) {
      result.reason = "diverged: joint speed beyond " + std::to_string(kMaxSpeedFactor) + "x its limit";
      break;
    }
    // A caging grasp holds only so much: above it the hand lets go and the episode ends.
    if (spec.grasp_max_force_N && f_WH.norm() > *spec.grasp_max_force_N) {
      sim.ReleaseGrasp();
      result.reason = "grasp-lost";
      result.peak_force_N = std::max(result.peak_force_N, f_WH.norm());
      break;
    }
    min_limit_margin_rad = std::min(min_limit_margin_rad, limit_margin_rad(state.q));
    if (base_metrics) base_metrics->Observe(X_WP, state.q, &result);
    const double grasp_error_m = sim.GraspError_m();
    result.max_grasp_error_m = std::max(result.max_grasp_error_m, grasp_error_m);
    if (grasp_error_m > kMaxGraspError_m) {
      result.reason = "diverged: grasp drift";
      break;
    }
    RecordContacts(sim.Contacts(), world.time_step_s, &result);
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
    const ControllerTelemetry& telemetry = robot.controller->telemetry();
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
      sample.X_WP = X_WP;
      sample.state = &state;
      sample.telemetry = &telemetry;
      options.observer(sample);
    }
    if (truth.q >= mech.target) {
      result.success = true;
      result.reason = "target-reached";
      break;
    }
    if (telemetry.verdict != controller::StallVerdict::kWorking) {  // the robot gave up
      result.reason = controller::ToString(telemetry.verdict);
      break;
    }
  }
  result.min_joint_limit_margin_deg = min_limit_margin_rad * 180.0 / M_PI;
  result.opening = truth.q;
  result.time_s = sim.time_s() - handover_s;
  result.sim_time_s = sim.time_s();
  result.perp_force_ratio = perp_count > 0 ? perp_sum / static_cast<double>(perp_count) : 0.0;
  result.wall_time_s = Seconds(wall_start);
  return result;
}

}  // namespace ajar::sim
