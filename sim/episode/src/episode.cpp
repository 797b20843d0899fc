#include "ajar/sim/episode.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <string>

#include "ajar/geometry/approach_planner.h"
#include "ajar/geometry/kinematic_chain.h"
#include "ajar/geometry/self_collision.h"
#include "ajar/physics/bullet_world.h"
#include "ajar/physics/sensor_faults.h"
#include "ajar/robot/robot_model.h"
#include "ajar/robot/start_grasp.h"
#include "ajar/sim/approach.h"
#include "ajar/sim/world_model.h"
#include "approach_motion.h"
#include "controller_contract.h"
#include "episode_metrics.h"
#include "simulated_robot.h"

namespace ajar::sim {

using config::MechanismSpec;
using config::WorldSpec;
using controller::VectorJ;
using geometry::ApproachStatus;
using physics::BulletWorld;
using robot::ControllerContext;
using robot::RobotSpec;
using robot::RobotState;

namespace {

constexpr double kMaxGraspError_m = 0.05;  // a grasp this far apart has failed numerically
constexpr int kMaxSpeedFactor = 3;         // joint speed beyond this times its limit: diverged

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

MechanismTruth Truth(const physics::MechanismState& state) {
  return {state.q, state.qdot, state.p_WH, state.tangent_W};
}

// Where the robot starts: a mobile robot from home where the world file puts it (it drives to
// its placement), else where it stands for this task.
RobotSpec StartingRobot(const WorldSpec& world, int mechanism_index, EpisodeStart start) {
  return start == EpisodeStart::kHome && world.robot.mobile_base
             ? world.robot
             : world.RobotForTask(mechanism_index);
}

}  // namespace

// The inputs and the robot's models, fixed for the episode's life; the simulated world, the robot
// and everything measured, rebuilt by each Reset().
struct Episode::Impl {
  Impl(const WorldSpec& world, int mechanism_index, const EpisodeOptions& options);

  void Clear();
  bool Plan(VectorJ* q_start, geometry::ApproachPlan* plan, BasePlan* base_plan);
  bool Solved(ApproachStatus status);
  void Build(const VectorJ& q_start);
  bool MakeController();
  bool Approach(geometry::ApproachPlan* plan, const BasePlan& base_plan);
  void HandOver();
  void Step();
  void ReadSensors();
  // The ground-truth checks after a step that end the episode before the step counts; whether it
  // goes on.
  bool TruthHolds();
  void Observe();
  void Finish(std::string reason, bool success = false);
  void Fill(EpisodeResult* result) const;

  // Inputs.
  const WorldSpec world;
  const int mechanism_index;
  const EpisodeOptions options;
  const MechanismSpec& mechanism;
  const bool from_home;
  const RobotSpec spec;
  const robot::ControllerFactory factory;
  const long max_steps;  // control periods within the task's time limit
  // The robot's models: its belief, from which the simulator's bodies are built too.
  const geometry::KinematicChain chain;
  const std::optional<geometry::PlatformModel> platform;
  const std::optional<geometry::Payload> sensor;
  /// The robot's map: what the approach plans in and a mobile base keeps its platform from.
  const std::optional<geometry::CollisionWorld> model;
  const ControllerContext context;
  const VectorJ speed_limit;  // (n x 1), rad/s

  // One run, from Reset().
  EpisodePhase phase = EpisodePhase::kNotReset;
  std::chrono::steady_clock::time_point wall_start;
  EpisodeResult result;
  std::unique_ptr<BulletWorld> sim;
  std::unique_ptr<SimulatedRobot> robot;
  std::unique_ptr<robot::RobotController> controller;
  std::optional<physics::FaultySensors> faults;
  std::optional<EpisodeMetrics> metrics;
  bool handed_over = false;  // the set-point controller has the robot (its Start() succeeded)
  double handover_s = 0;     // simulated time of the hand-over
  long control_steps = 0;
  // Ground truth.
  RobotState state;  // the robot's sensors without faults (the low-level layer's encoders)
  MechanismTruth truth;
  Eigen::Vector3d f_WH = Eigen::Vector3d::Zero();
  Eigen::Isometry3d X_WP = Eigen::Isometry3d::Identity();  // the platform (mobile robots)
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();  // the arm base (moves with a platform)
  // The robot's view.
  const RobotState* seen = &state;  // state through the faults
  robot::RobotCommand command;
  const robot::ControllerTelemetry no_telemetry{};
};

Episode::Impl::Impl(const WorldSpec& world_in, int index, const EpisodeOptions& options_in)
    : world(world_in),
      mechanism_index(index),
      options(options_in),
      mechanism(world.mechanisms.at(static_cast<std::size_t>(index))),
      from_home(options.start == EpisodeStart::kHome),
      spec(StartingRobot(world, index, options.start)),
      factory(EpisodeController(world, index, options)),
      max_steps(static_cast<long>(std::ceil(mechanism.time_limit_s / world.time_step_s))),
      chain(robot::LoadRobotChain(world.robot)),
      platform(spec.mobile_base ? std::optional(robot::LoadRobotPlatform(world.robot))
                                : std::nullopt),
      sensor(spec.ft_sensor_link.empty()
                 ? std::nullopt
                 : std::optional(robot::LoadWristSensor(world.robot, chain))),
      model(from_home || spec.mobile_base ? std::optional(BuildCollisionWorld(world))
                                          : std::nullopt),
      context{chain,
              spec.actuation,
              chain.limits(),
              chain.velocity_limits(),
              chain.effort_limits(),
              world.time_step_s,
              spec.X_WB,
              world.gravity_W,
              sensor ? &*sensor : nullptr,
              platform ? &*platform : nullptr,
              spec.mobile_base ? &*spec.mobile_base : nullptr,
              robot::TaskHint{mechanism.initial_direction_W},
              model ? &*model : nullptr},
      speed_limit(chain.velocity_limits()) {}

void Episode::Impl::Clear() {
  phase = EpisodePhase::kNotReset;
  wall_start = std::chrono::steady_clock::now();
  result = EpisodeResult();
  result.world = world.path;
  result.mechanism = mechanism.name;
  result.controller = factory.name;
  result.target = mechanism.target;
  result.opening_unit = mechanism.rotates() ? "rad" : "m";
  // The controller goes before the world and the robot it may point into.
  controller.reset();
  robot.reset();
  sim.reset();
  faults.reset();
  metrics.emplace(chain.limits(), max_steps, factory.force_limit_N);
  if (platform && world.params.mobile)
    metrics->MeasureBase(chain, *platform, world.params.mobile->zone);
  handed_over = false;
  handover_s = 0;
  control_steps = 0;
  state = RobotState();
  truth = MechanismTruth();
  f_WH.setZero();
  X_WP.setIdentity();
  X_WB = spec.X_WB;
  seen = &state;
  command = robot::RobotCommand();
}

// The start: from home the approach's plans (a stationary arm all of it; a mobile robot its base
// now, its arm once the base has arrived), else the start grasp. The plans are the robot's own,
// on its model of the world (mechanisms closed), never the simulator's. False: the episode ended.
bool Episode::Impl::Plan(VectorJ* q_start, geometry::ApproachPlan* plan, BasePlan* base_plan) {
  if (!from_home) {
    const VectorJ seed = robot::StartGraspSeed(chain, spec, mechanism.p_WH);
    const auto start = robot::SolveStartGrasp(chain, spec, mechanism.p_WH, seed);
    if (!start) {
      Finish("no-ik");
      return false;
    }
    *q_start = start->q;
    // A start where the arm overlaps itself would fire the simulator's contact impulses on the
    // first step: the episode ends there, naming the links (home is checked at load).
    if (spec.self_collision) {
      if (const auto overlap = geometry::DeepestSelfOverlap(chain, *spec.self_collision, *q_start)) {
        Finish("start-self-collision: " + geometry::Describe(chain, *overlap));
        return false;
      }
    }
    return true;
  }
  *q_start = RobotHome(world);
  result.approached = true;
  const std::uint64_t plan_seed = options.seed;  // folded into the planners' 32 bits there
  if (platform) {
    *base_plan = PlanBase(world, chain, *platform, *model, mechanism, *q_start, plan_seed);
    result.plan_time_ms = base_plan->plan_time_ms;
    result.path_clearance_m = base_plan->clearance_m;
    return Solved(base_plan->status);
  }
  *plan = geometry::PlanApproach(chain, spec.X_WB, *model,
                                 StartApproachRequest(world, chain, *model, mechanism, *q_start),
                                 WorldApproachOptions(world, plan_seed));
  result.plan_time_ms = plan->plan_time_ms;
  result.path_clearance_m = plan->path_clearance_m;
  return Solved(plan->status);
}

// Whether a plan was found; the episode ends if not.
bool Episode::Impl::Solved(ApproachStatus status) {
  if (status == ApproachStatus::kSolved) return true;
  Finish(status == ApproachStatus::kNoIk           ? "no-ik"
         : status == ApproachStatus::kPlanTimeout ? "plan-timeout"
                                                  : "no-path");
  return false;
}

// The simulated world with the robot at q_start (n x 1), holding the handle unless it starts
// from home.
void Episode::Impl::Build(const VectorJ& q_start) {
  sim = std::make_unique<BulletWorld>(world.gravity_W, world.time_step_s, world.solver_iterations);
  if (platform) {
    sim->AddMobileArm(chain, *platform, *spec.mobile_base, q_start);
  } else {
    sim->AddArm(chain, spec.X_WB, q_start);
  }
  // The arm's links collide with each other, the pairs the robot's filter checks (the planner's
  // and the start checks' pairs; without a filter, all but adjacent links). Their storage is made
  // here, so a step in which two links come near or touch allocates nothing.
  sim->SetArmSelfCollision(chain, spec.self_collision ? *spec.self_collision
                                                      : geometry::SelfCollisionFilter());
  if (sensor) sim->AddWristSensor(*sensor);
  for (const auto& furniture : world.furniture) sim->AddFurniture(furniture);
  for (const auto& m : world.mechanisms) sim->AddMechanism(m);
  if (!from_home) sim->Grasp(mechanism_index);
  robot = std::make_unique<SimulatedRobot>(sim.get(), world, spec, chain,
                                           platform ? &*platform : nullptr);
  if (from_home && robot->servo() != nullptr) robot->servo()->Reset(q_start);
  if (robot->impedance() != nullptr)
    result.stiffness_bound = robot->impedance()->stiffness().Describe(chain, world.time_step_s);
}

bool Episode::Impl::MakeController() {
  std::string failure = ControllerFailure("make", [&] { controller = factory.make(context); });
  if (failure.empty() && !controller) failure = "make returned no controller";
  if (!failure.empty()) {
    Finish("controller-error: " + failure);
    return false;
  }
  return true;
}

// Executes the approach from home up to the hand-over. A mobile robot drives its base, then plans
// its arm from where the base stopped. False: the episode ended.
bool Episode::Impl::Approach(geometry::ApproachPlan* plan, const BasePlan& base_plan) {
  ApproachMotion motion(sim.get(), robot.get(), &*metrics);
  if (platform) {
    if (!motion.Base(base_plan.trajectory, kBaseSettle_s)) {
      Finish("approach-collision");
      return false;
    }
    *plan = PlanMobileArm(world, chain, *platform, *model, mechanism, sim->ReadBase().pose_W,
                          sim->ReadArm().q, options.seed);
    result.plan_time_ms += plan->plan_time_ms;
    if (!Solved(plan->status)) return false;
    result.path_clearance_m = std::min(result.path_clearance_m, plan->path_clearance_m);
  }
  const Eigen::Isometry3d X_WB_grasp = robot->X_WB();
  const std::string failed = ExecuteApproach(sim.get(), chain, *plan, &motion, X_WB_grasp,
                                             mechanism_index);
  if (!failed.empty()) {
    Finish(failed);
    return false;
  }
  return true;
}

// The set-point controller takes over: its clock and the episode's metrics start now.
void Episode::Impl::HandOver() {
  if (from_home) result.approach_time_s = sim->time_s();
  handover_s = sim->time_s();
  result.has_base = platform.has_value();
  ReadSensors();
  truth = Truth(sim->ReadMechanism(mechanism_index));
  f_WH = sim->GraspForce_W();
  if (world.params.faults.any()) {
    faults.emplace(world.params.faults, options.seed);
    seen = &faults->Measure(state);
  }
  const std::string failure =
      ControllerFailure("Start()", [&] { controller->Start(*seen, context.hint); });
  if (!failure.empty()) {
    Finish("controller-error: " + failure);
    return;
  }
  if (robot->servo() != nullptr) robot->servo()->Reset(state.q);
  const int n = chain.num_joints();
  command.tau_Nm = VectorJ::Zero(n);
  command.q_d_rad = state.q;
  command.qdot_rad_per_s = VectorJ::Zero(n);
  handed_over = true;
  metrics->StartControl(state.q, X_WP, truth.p_WH);
  phase = EpisodePhase::kControl;
  if (control_steps >= max_steps) Finish("time-limit");
}

// The robot's sensors after a step, as they truly are (the faults apply to the copy the
// controller gets).
void Episode::Impl::ReadSensors() {
  const physics::ArmReading reading = sim->ReadArm();
  state.time_s = sim->time_s() - handover_s;
  state.q = reading.q;
  state.qdot = reading.qdot;
  if (robot && spec.actuation == robot::Actuation::kTorque) {
    state.has_joint_torque = true;
    state.tau_J_Nm = robot->applied_torques_Nm();
  }
  if (sensor) {
    const physics::WrenchReading wrench = sim->ReadWrench();
    state.has_wrench = true;
    state.f_S = wrench.f_S;
    state.m_S = wrench.m_S;
  }
  if (platform) {
    const physics::BaseReading base = sim->ReadBase();
    state.has_base = true;
    state.base_pose_W = base.pose_W;
    state.base_velocity_W = base.velocity_W;
    X_WP = sim->PlatformPose();
    X_WB = X_WP * platform->X_PA;
  }
}

void Episode::Impl::Step() {
  if (phase != EpisodePhase::kControl) return;
  controller->Update(*seen, &command);
  if (const char* failure = controller->failure(); failure != nullptr) {
    Finish(std::string("controller-error: ") + failure);
    return;
  }
  // A command that breaks the contract (robot_controller.h) never reaches the robot.
  if (const char* problem = CommandProblem(command, spec.actuation, chain.num_joints());
      problem != nullptr) {
    Finish(std::string("controller-error: ") + problem);
    return;
  }
  robot->Step(command, state.q, state.qdot, X_WB);
  ++control_steps;
  ReadSensors();
  if (faults) seen = &faults->Measure(state);
  truth = Truth(sim->ReadMechanism(mechanism_index));
  f_WH = sim->GraspForce_W();
  if (!TruthHolds()) return;
  Observe();
  if (truth.opening >= mechanism.target) return Finish("target-reached", true);
  const controller::StallVerdict verdict = controller->telemetry().verdict;
  if (verdict != controller::StallVerdict::kWorking)  // the robot gave up
    return Finish(controller::ToString(verdict));
  if (control_steps >= max_steps) Finish("time-limit");
}

bool Episode::Impl::TruthHolds() {
  if (!state.q.allFinite() || !state.qdot.allFinite() || !std::isfinite(truth.opening)) {
    Finish("diverged: non-finite state");
    return false;
  }
  // A joint far beyond its speed limit has been flung by the solver, not driven by a motor.
  if ((state.qdot.cwiseAbs() - kMaxSpeedFactor * speed_limit).maxCoeff() > 0) {
    Finish("diverged: joint speed beyond " + std::to_string(kMaxSpeedFactor) + "x its limit");
    return false;
  }
  // A caging grasp holds only so much: above it the hand lets go and the episode ends.
  if (spec.grasp_max_force_N && f_WH.norm() > *spec.grasp_max_force_N) {
    sim->ReleaseGrasp();
    metrics->ObserveGraspLoss(f_WH);
    Finish("grasp-lost");
    return false;
  }
  const double grasp_error_m = sim->GraspError_m();
  metrics->ObservePosture(state.q, X_WP, grasp_error_m);
  if (grasp_error_m > kMaxGraspError_m) {
    Finish("diverged: grasp drift");
    return false;
  }
  return true;
}

// The step's metrics and the observer.
void Episode::Impl::Observe() {
  metrics->RecordContacts(sim->Contacts(), world.time_step_s);
  const robot::ControllerTelemetry& telemetry = controller->telemetry();
  metrics->ObserveHandle(state.time_s, truth.p_WH, truth.tangent_W, f_WH, telemetry.d_hat_W);
  if (options.observer) {
    StepSample sample;
    sample.time_s = state.time_s;
    sample.opening = truth.opening;
    sample.f_WH = f_WH;
    sample.tangent_W = truth.tangent_W;
    sample.p_WH = truth.p_WH;
    sample.X_WP = X_WP;
    sample.state = &state;
    sample.telemetry = &telemetry;
    options.observer(sample);
  }
}

// The one end of every episode: its reason, its times and figures, the wall time.
void Episode::Impl::Finish(std::string reason, bool success) {
  // Ended before the hand-over, the mechanism is where the approach left it.
  if (sim && !handed_over) truth = Truth(sim->ReadMechanism(mechanism_index));
  result.reason = std::move(reason);
  result.success = success;
  Fill(&result);
  result.wall_time_s = Seconds(wall_start);
  phase = EpisodePhase::kDone;
}

void Episode::Impl::Fill(EpisodeResult* r) const {
  r->steps = robot ? robot->steps() : 0;
  if (sim) {
    r->opening = truth.opening;
    r->sim_time_s = sim->time_s();
    if (from_home && !handed_over) r->approach_time_s = sim->time_s();
    if (handed_over) r->time_s = sim->time_s() - handover_s;
  }
  metrics->WriteTo(r);
}

Episode::Episode(const WorldSpec& world, int mechanism_index, const EpisodeOptions& options)
    : impl_(std::make_unique<Impl>(world, mechanism_index, options)) {}
Episode::~Episode() = default;
Episode::Episode(Episode&&) noexcept = default;
Episode& Episode::operator=(Episode&&) noexcept = default;

void Episode::Reset() {
  Impl& m = *impl_;
  m.Clear();
  VectorJ q_start(m.chain.num_joints());
  geometry::ApproachPlan plan;
  BasePlan base_plan;
  if (!m.Plan(&q_start, &plan, &base_plan)) return;
  m.Build(q_start);
  if (!m.MakeController()) return;
  if (m.from_home && !m.Approach(&plan, base_plan)) return;
  m.HandOver();
}

void Episode::Step() { impl_->Step(); }

EpisodePhase Episode::phase() const { return impl_->phase; }

EpisodeResult Episode::Result() const {
  if (done()) return impl_->result;
  EpisodeResult r = impl_->result;
  if (impl_->metrics) impl_->Fill(&r);
  return r;
}

double Episode::sim_time_s() const { return impl_->sim ? impl_->sim->time_s() : 0.0; }
double Episode::time_s() const { return impl_->handed_over ? impl_->state.time_s : 0.0; }
long Episode::steps() const { return impl_->robot ? impl_->robot->steps() : 0; }
const RobotState& Episode::true_state() const { return impl_->state; }
const MechanismTruth& Episode::true_mechanism() const { return impl_->truth; }
const Eigen::Vector3d& Episode::true_handle_force_W() const { return impl_->f_WH; }
const Eigen::Isometry3d& Episode::true_platform_pose() const { return impl_->X_WP; }
const RobotState& Episode::seen_state() const { return *impl_->seen; }
const robot::RobotCommand& Episode::last_command() const { return impl_->command; }
const robot::ControllerTelemetry& Episode::telemetry() const {
  return impl_->controller ? impl_->controller->telemetry() : impl_->no_telemetry;
}

EpisodeResult RunEpisode(const WorldSpec& world, int mechanism_index,
                         const EpisodeOptions& options) {
  Episode episode(world, mechanism_index, options);
  episode.Reset();
  while (!episode.done()) episode.Step();
  return episode.Result();
}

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

}  // namespace ajar::sim
