#pragma once
// One episode: the arm starts holding the handle of one mechanism of a world (or, from home, plans
// and executes its approach to the handle and grasps it) and runs its controller until the
// mechanism reaches the target opening, the time limit passes, or the run fails. Outcomes are
// measured from ground truth the controller never sees.
#include <cstdint>
#include <functional>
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
  /// within the planning time), "approach-collision" (from home: the arm touched something on the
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
  /// Mean share |f_perp| / |f| of the handle force orthogonal to the true motion direction, over
  /// the steps after the first 20 ms with |f| > 1 N.
  double perp_force_ratio = 0;
  /// Largest angle between the estimate and the true tangent once the handle has travelled 2 cm
  /// (0 if it never did).
  double max_estimate_error_deg = 0;
  double handle_travel_m = 0;  ///< path length of the handle
  double max_grasp_error_m = 0;  ///< largest gap the grasp constraint let open (solver accuracy)
  /// Smallest distance of any arm joint from either of its limits over the episode, deg.
  double min_joint_limit_margin_deg = 0;
  /// Simulated time during which the arm touched anything (furniture, a mechanism's body) other
  /// than through the grasp, and the largest such contact force.
  double arm_contact_time_s = 0;
  double max_contact_force_N = 0;
  std::string first_contact;  ///< "<body> ~ <body>" of the first contact, empty if none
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

/// Runs the episode on mechanism `mechanism_index` of `world` with the controller EpisodeController
/// picks. Never throws for a failed episode (that is a result, and so is a controller that breaks
/// its contract: a command of the wrong mode, size or a non-finite one, an exception from its
/// Start(): `controller-error: ...`); throws ConfigError / geometry::ModelError for unusable input.
EpisodeResult RunEpisode(const config::WorldSpec& world, int mechanism_index, const EpisodeOptions& options);

}  // namespace ajar::sim
