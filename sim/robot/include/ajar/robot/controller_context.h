#pragma once
// Plugging a controller into a robot: what the robot tells a controller when it is set up (its
// own model, how it takes commands, its limits, the control period, its wrist sensor and
// platform where it has them, the task hint), and the factory an episode calls with it. A
// controller of one's own runs exactly where the built-in laws run (builtin_controllers.h): the
// episode builds every controller through a ControllerFactory.
//
//   sim::EpisodeOptions options;
//   options.custom_controller = robot::ControllerFactory{
//       "my_pull", /*force_limit_N=*/30.0,
//       [](const robot::ControllerContext& context) { return std::make_unique<MyPull>(context); }};
//   sim::EpisodeResult result = sim::RunEpisode(world, mechanism_index, options);
//
// The controller itself implements RobotController (robot_controller.h) and keeps its real-time
// contract: Update() allocates nothing, blocks on nothing, throws nothing, and returns a finite
// command of a mode the robot takes (RobotTakes) with vectors of num_joints entries. A command that
// breaks it ends the episode as a failed result, `controller-error: <what>`, never a crash.
// Two fields of its telemetry() reach the episode: `verdict` (anything but kWorking: the robot has
// given up, and the episode ends with that reason) and `d_hat_W` (its constraint estimate, which
// EpisodeResult::max_estimate_error_deg compares with the truth; a controller without one reports
// the direction it pulls along). The rest is for traces.
#include <Eigen/Geometry>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "ajar/controller/types.h"
#include "ajar/geometry/collision_world.h"
#include "ajar/geometry/kinematic_chain.h"
#include "ajar/geometry/platform.h"
#include "ajar/robot/robot_controller.h"
#include "ajar/robot/robot_spec.h"

namespace ajar::robot {

/// Whether a robot of this actuation takes commands of this mode: a torque-controlled arm takes
/// joint torques and joint set-points (for its impedance layer), a velocity-controlled one joint
/// velocities (for its servo).
inline bool RobotTakes(Actuation actuation, CommandMode mode) {
  switch (mode) {
    case CommandMode::kJointTorque:
    case CommandMode::kJointSetpoint:
      return actuation == Actuation::kTorque;
    case CommandMode::kJointVelocity:
      return actuation == Actuation::kVelocity;
  }
  return false;
}

/// What the robot gives a controller when it is set up. Everything is the robot's own knowledge
/// (its model and configuration), none of it the simulator's truth. The references and pointers
/// stay valid for the whole episode, so a controller may keep them.
struct ControllerContext {
  /// The robot's kinematic and inertial model, base frame B to hand frame E (URDF); its
  /// num_joints() is the length of every joint vector of RobotState and RobotCommand.
  const geometry::KinematicChain& chain;
  Actuation actuation = Actuation::kTorque;  ///< which CommandModes it takes: RobotTakes
  controller::JointLimits joint_limits;      ///< position limits, rad (n x 1 each)
  VectorJ velocity_limits_rad_per_s;         ///< (n x 1), from the model
  VectorJ effort_limits_Nm;                  ///< (n x 1), from the model
  double control_period_s = 0;               ///< Update() is called once per period
  /// Where the robot believes its arm base B is at the start, in W (a mobile robot's moves with
  /// its platform: X_WP(odometry) * platform->X_PA).
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  Eigen::Vector3d gravity_W = Eigen::Vector3d::Zero();  ///< m/s^2
  /// The wrist force/torque sensor's frame S and the hand beyond it (the load the sensor reads
  /// at rest); nullptr: the robot has no sensor (RobotState::has_wrench stays false).
  const geometry::Payload* wrist_sensor = nullptr;
  /// A mobile robot's platform model and base limits; nullptr for a stationary arm.
  const geometry::PlatformModel* platform = nullptr;
  const MobileBaseSpec* mobile_base = nullptr;
  /// The task as the robot is told it (only a first guess of the pull direction).
  TaskHint hint;
  /// The robot's map of the static world (sim/world_model.h: furniture and mechanisms, closed),
  /// what a mobile robot's base keeps its platform from; nullptr: no map.
  const geometry::CollisionWorld* world_model = nullptr;
};

/// How an episode makes its controller.
struct ControllerFactory {
  /// Names the controller in results (EpisodeResult::controller) and traces; not empty.
  std::string name;
  /// The limit the controller keeps the force it applies under, N, for the trace's header (the
  /// dashed line of `ajar plot trace`); nullopt: the controller states none.
  std::optional<double> force_limit_N;
  /// Makes the controller for one episode; called once, before Start(). May throw ConfigError
  /// (the episode then throws it: the robot cannot run this controller).
  std::function<std::unique_ptr<RobotController>(const ControllerContext&)> make;
};

}  // namespace ajar::robot
