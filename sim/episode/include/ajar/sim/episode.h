#pragma once
// One episode: the arm starts holding the handle of one mechanism of a world (or, from home, plans
// and executes its approach to the handle and grasps it) and runs its controller until the
// mechanism reaches the target opening, the time limit passes, or the run fails. Outcomes are
// measured from ground truth the controller never sees.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "ajar/config/world_spec.h"
#include "ajar/robot/controller_context.h"
#include "ajar/robot/robot_controller.h"

namespace ajar::sim {

/// The outcome of one episode (the JSON object of `ajar run --json`).
struct EpisodeResult {
  std::string world;
  std::string mechanism;
  std::string controller;
  bool success = false;
  /// "target-reached", "time-limit", "no-ik", "no-path" (from home: no collision-free approach
  /// within the planner's iterations), "plan-timeout" (from home: the planner's wall-clock
  /// safety net fired first), "approach-collision" (from home: the arm touched something on the
  /// way to the handle), "approach-missed" (from home: the hand ended the approach farther than
  /// 5 mm from the handle), "blocked" / "at-limit" (the robot gave up:
  /// controller/stall_monitor.h), "grasp-lost" (the grasp let go above robot.grasp_max_force_N),
  /// "diverged: <what>" (a non-finite state, the grasp drifting apart, a joint beyond 3x its speed
  /// limit), "controller-error: <what>" (the controller broke its contract: a command of a mode
  /// the robot does not take, of the wrong size or not finite; its Start() threw).
  std::string reason;
  double opening = 0;  ///< final opening, rad or m
  double target = 0;   ///< rad or m
  std::string opening_unit;  ///< "rad" or "m"
  /// Simulated time from the hand-over to the set-point controller until the episode ended (the
  /// approach of a start from home not counted: approach_time_s). This and every metric below
  /// but the contacts count from the hand-over.
  double time_s = 0;
  double peak_force_N = 0;  ///< largest handle force after the first 20 ms
  /// Largest handle force in the first 20 ms after the hand-over, which peak_force_N leaves out:
  /// what the start itself costs (a start the arm cannot hold shows here first).
  double start_peak_force_N = 0;
  /// Mean share |f_perp| / |f| of the handle force orthogonal to the true motion direction, over
  /// the steps after the first 20 ms with |f| > 1 N.
  double perp_force_ratio = 0;
  /// Over the steps after the first 20 ms: the 99th percentile of the handle force (nearest
  /// rank), the share of steps whose handle force passed the controller's stated force limit
  /// (nullopt when it states none: ControllerFactory::force_limit_N) and the mean magnitude of
  /// the handle force orthogonal to the true motion direction, N.
  double p99_force_N = 0;
  std::optional<double> force_above_limit_share;
  double mean_perp_force_N = 0;
  /// Largest angle between the estimate and the true tangent once the handle has travelled 2 cm
  /// (0 if it never did).
  double max_estimate_error_deg = 0;
  double handle_travel_m = 0;  ///< path length of the handle
  double max_grasp_error_m = 0;  ///< largest gap the grasp constraint let open (solver accuracy)
  /// Smallest distance of any arm joint from either of its limits over the episode, deg.
  double min_joint_limit_margin_deg = 0;
  /// Simulated time during which the arm touched anything (furniture, a mechanism's body, itself:
  /// two links its self-collision filter checks) other than through the grasp, and the largest
  /// such contact force.
  double arm_contact_time_s = 0;
  double max_contact_force_N = 0;
  std::string first_contact;  ///< "<body> ~ <body>" of the first contact, empty if none
  /// The joints whose impedance stiffness the layer's stability limit bounds, and to what
  /// (robot::ImpedanceStiffness::Describe); empty when none is (every shipped arm).
  std::string stiffness_bound;
  /// Of arm_contact_time_s, the time during which a mobile robot's platform ("base/...") touched
  /// something, and the first such contact.
  double base_contact_time_s = 0;
  std::string first_base_contact;
  // A mobile robot's platform (has_base false for a stationary arm: the fields stay 0).
  bool has_base = false;
  /// Smallest signed distance of the arm's checked links (those of the critical zone, Sec. 2.3,
  /// as capsules) to the platform's own shapes (their bounding box), and to the critical zone
  /// around it (its margin from the parameters), from the true configuration; < 0: inside.
  double min_arm_base_distance_m = 0;
  double min_arm_zone_distance_m = 0;
  double base_travel_m = 0;        ///< path length of the platform frame's origin
  double base_rotation_deg = 0;    ///< summed |yaw change|
  // A start from home (approached false for a start on the handle: the fields stay 0).
  bool approached = false;
  /// Wall time of the approach's plans (sim/approach.h): a mobile robot's base placement and
  /// path, and its arm's plan from where the base stopped.
  double plan_time_ms = 0;
  /// Simulated time from home until the hand-over (transit, grasp line, the grasp's settling).
  double approach_time_s = 0;
  /// The planned transit's clearance from the robot's model, m (a mobile robot: the smaller of
  /// its base path's and its arm's).
  double path_clearance_m = 0;
  double sim_time_s = 0;        ///< all simulated time, the approach included
  /// Wall time of Reset() and the steps (the loading of the robot's models when an Episode is
  /// constructed not counted).
  double wall_time_s = 0;
  long steps = 0;
};

/// What one step looked like, for traces and tests.
struct StepSample {
  double time_s = 0;
  double opening = 0;
  Eigen::Vector3d f_WH = Eigen::Vector3d::Zero();      ///< true handle force by the robot
  Eigen::Vector3d tangent_W = Eigen::Vector3d::Zero();  ///< true motion direction
  Eigen::Vector3d p_WH = Eigen::Vector3d::Zero();
  Eigen::Isometry3d X_WP = Eigen::Isometry3d::Identity();  ///< platform (mobile robots)
  const robot::RobotState* state = nullptr;
  const robot::ControllerTelemetry* telemetry = nullptr;
};

/// Where an episode starts.
enum class EpisodeStart {
  kGrasped,  ///< the hand on the handle (the start grasp's IK; sim/start_grasp.h)
  kHome,     ///< the arm at robot.home_deg: plan, approach, grasp, then operate (sim/approach.h)
};

/// "grasped", "home".
const char* ToString(EpisodeStart start);
/// The start named `name`, nullopt for any other name.
std::optional<EpisodeStart> EpisodeStartFromString(const std::string& name);

struct EpisodeOptions {
  /// Where the episode starts. From home a stationary arm plans its approach from where it
  /// stands; a mobile robot starts at robot.base_pose (not a task's robot_base_pose), places its
  /// base, drives there and plans its arm from where the base stopped (sim/approach.h).
  EpisodeStart start = EpisodeStart::kGrasped;
  /// The set-point law; nullopt: the robot's own (joint for a torque-controlled arm, cartesian for
  /// the admittance-controlled mobile manipulator).
  std::optional<robot::ControllerKind> controller;
  /// A controller of one's own (controller_context.h) instead of a built-in law; `controller`
  /// must then be nullopt. Its name and make must be set.
  std::optional<robot::ControllerFactory> custom_controller;
  /// Called after every step when set (no allocation is asked of it).
  std::function<void(const StepSample&)> observer;
  /// Seeds the sensor noise (params.faults) and the approach plan; the same seed gives the same
  /// episode.
  std::uint64_t seed = 0;
};

/// Why `kind` cannot drive the world's robot ("" when it can): the joint-space laws need a
/// torque-controlled arm, the Cartesian admittance law the mobile manipulator.
std::string ControllerMismatch(const config::WorldSpec& world, robot::ControllerKind kind);

/// The factory of the controller an episode on mechanism `mechanism_index` of `world` with
/// `options` runs: options.custom_controller, or the built-in law options.controller (by default
/// the robot's own, DefaultController) with world.params. Throws ConfigError for a law the robot
/// cannot run (ControllerMismatch), both a law and a custom controller asked for, or a custom
/// controller without a name or a make.
robot::ControllerFactory EpisodeController(const config::WorldSpec& world, int mechanism_index,
                                           const EpisodeOptions& options);

/// Ground truth of the episode's mechanism: the simulator's, which the robot never sees.
struct MechanismTruth {
  double opening = 0;       ///< rad or m (0 closed; a crank's accumulated angle)
  double opening_rate = 0;  ///< rad/s or m/s
  Eigen::Vector3d p_WH = Eigen::Vector3d::Zero();  ///< the handle point, m
  /// Unit tangent of the handle's path in the opening direction (the constraint the robot must
  /// discover).
  Eigen::Vector3d tangent_W = Eigen::Vector3d::UnitX();
};

/// Where an Episode stands.
enum class EpisodePhase {
  kNotReset,  ///< constructed (or its last Reset() threw): Step() does nothing
  kControl,   ///< the set-point controller drives the robot: each Step() is one control period
  kDone,      ///< over: Result() is final, Step() does nothing
};

/// One episode as an object to step by hand (a debugger; Python's reset/step): RunEpisode is
/// `Episode e(world, i, options); e.Reset(); while (!e.done()) e.Step(); return e.Result();`.
///
/// Two views of the robot are kept apart. Ground truth (`true_*`) is the simulator's: the metrics
/// and the robot's own low-level layer (its encoders) use it. The robot's view (`seen_state`,
/// `last_command`, `telemetry`) is what the controller got and did: the truth through the sensor
/// faults of the parameter file (params.faults), the same values without faults.
///
/// All memory of a control cycle is taken in Reset(): Step() allocates nothing unless the episode
/// ends in it (its reason) or an observer does (EpisodeOptions::observer).
class Episode {
 public:
  /// An episode on mechanism `mechanism_index` of `world` (both copied) with `options`: loads the
  /// robot's models and picks its controller (EpisodeController). Throws what EpisodeController and
  /// the model loaders throw (ConfigError, geometry::ModelError, std::out_of_range for an index
  /// beyond the world's mechanisms).
  Episode(const config::WorldSpec& world, int mechanism_index, const EpisodeOptions& options);
  ~Episode();
  Episode(Episode&&) noexcept;
  Episode& operator=(Episode&&) noexcept;
  Episode(const Episode&) = delete;
  Episode& operator=(const Episode&) = delete;

  /// Starts the episode afresh: builds the simulated world; on a start from home plans and
  /// executes the approach up to the hand-over (the grasp closed and settled), else finds the
  /// start grasp; makes and starts the controller. The episode may be over after it (no-ik,
  /// no-path, approach-collision, approach-missed, controller-error: done()). Called again it runs
  /// the same episode bit for bit (the same inputs and seed). Throws ConfigError /
  /// geometry::ModelError for unusable input (as RunEpisode), and leaves the episode kNotReset.
  void Reset();
  /// One control period: the robot's sensors (through the faults) to the controller, its command
  /// checked against the controller contract, the robot's low-level layer and its motors'
  /// saturation, one physics step, the ground-truth checks (divergence, the grasp's hold, the
  /// target, the robot giving up, the time limit) and metrics, then the observer. Does nothing
  /// unless phase() is kControl.
  void Step();

  EpisodePhase phase() const;
  bool done() const { return phase() == EpisodePhase::kDone; }
  /// The outcome: final once done(); before, the figures so far (reason empty, success false).
  EpisodeResult Result() const;

  // Time.
  double sim_time_s() const;  ///< all simulated time, the approach included
  /// Simulated time since the hand-over (the controller's clock: RobotState::time_s); 0 before.
  double time_s() const;
  long steps() const;  ///< physics steps so far, the approach's included

  // Ground truth (the simulator's; the controller never sees it). Before Reset() or when the
  // episode ended before the hand-over: what was last read (empty joint vectors before any).
  /// The robot's sensors as they truly are after the last step: time since the hand-over, q,
  /// qdot, and the wrist wrench and base odometry where the robot has them.
  const robot::RobotState& true_state() const;
  const MechanismTruth& true_mechanism() const;
  /// The force the robot applied to the handle through the grasp in the last step, N, in W.
  const Eigen::Vector3d& true_handle_force_W() const;
  /// The platform frame P in W; identity for a stationary arm.
  const Eigen::Isometry3d& true_platform_pose() const;

  // The robot's view.
  /// What the controller gets in the next Step() (and got in the last one's sensors): true_state()
  /// through the sensor faults (their noise, bias and delay); equal to it without faults.
  const robot::RobotState& seen_state() const;
  /// The controller's last command (at the hand-over: zero torques, q_d = q, zero velocities).
  const robot::RobotCommand& last_command() const;
  /// The controller's internal state; default values while there is no controller.
  const robot::ControllerTelemetry& telemetry() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Runs the episode on mechanism `mechanism_index` of `world` with the controller EpisodeController
/// picks: Episode's Reset() and Step() until done. Never throws for a failed episode (that is a
/// result, and so is a controller that breaks its contract: a command of the wrong mode, size or a
/// non-finite one, an exception from its Start(): `controller-error: ...`); throws ConfigError /
/// geometry::ModelError for unusable input.
EpisodeResult RunEpisode(const config::WorldSpec& world, int mechanism_index,
                         const EpisodeOptions& options);

}  // namespace ajar::sim
