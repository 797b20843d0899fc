#pragma once
// Plain configuration structs of the world and parameter files (format: worlds/README.md), read
// and validated once by world_file.h. Units SI, frames as in ajar/controller/types.h; every pose
// is of the named thing in the world frame W unless its name says otherwise. There are no
// defaults here: every value comes from a file. The robot's own parts (its description and its
// controllers' parameters) are the robot side's structs (ajar/robot/robot_spec.h,
// controller_params.h), which a world and a parameter file hold.
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "ajar/geometry/kinematic_chain.h"
#include "ajar/robot/controller_params.h"
#include "ajar/robot/robot_spec.h"

namespace ajar::config {

/// The simulated robot's imperfections (the `faults:` section of a parameter file; absent: ideal
/// sensors and actuators). Not controller parameters: the controller never reads them, it only
/// suffers them. Noise is Gaussian (standard deviations), drawn from the episode's seed; a bias
/// has the given magnitude in a direction drawn once per episode.
struct SensorFaults {
  double encoder_noise_rad = 0;          ///< on each measured joint position
  double encoder_resolution_rad = 0;     ///< positions are rounded to multiples of this (0: none)
  double velocity_noise_rad_per_s = 0;   ///< on each measured joint velocity
  double ft_force_noise_N = 0;           ///< on each force axis of the wrist sensor
  double ft_torque_noise_Nm = 0;         ///< on each torque axis
  double ft_force_bias_N = 0;            ///< magnitude of the sensor's force offset
  double ft_torque_bias_Nm = 0;          ///< magnitude of its torque offset
  double joint_torque_noise_Nm = 0;      ///< on each joint torque sensor's reading
  double joint_torque_bias_Nm = 0;       ///< each joint torque sensor's offset (sign drawn)
  int control_delay_cycles = 0;          ///< the controller sees the sensors this many cycles late
  /// The motors deliver at most this share of the model's effort limits (1: what the URDF says).
  double torque_limit_scale = 1;
  bool any() const {
    return encoder_noise_rad > 0 || encoder_resolution_rad > 0 || velocity_noise_rad_per_s > 0 ||
           ft_force_noise_N > 0 || ft_torque_noise_Nm > 0 || ft_force_bias_N > 0 ||
           ft_torque_bias_Nm > 0 || joint_torque_noise_Nm > 0 || joint_torque_bias_Nm > 0 ||
           control_delay_cycles > 0 || torque_limit_scale < 1;
  }
};

/// The approach from home (`approach:`): what the planner keeps clear and how fast the arm moves
/// (geometry::ApproachOptions; the rest of its settings are sim::StartApproachOptions's own).
struct ApproachParams {
  double standoff_m = 0;            ///< the pre-grasp: the hand this far back from the handle
  double world_clearance_m = 0;     ///< the planned path: arm vs the robot's model of the world
  double self_clearance_m = 0;      ///< between non-adjacent links
  double grasp_clearance_m = 0;     ///< the grasp line: arm vs all but the target mechanism
  double motion_resolution_rad = 0; ///< joint-space step between checked states
  /// RRTConnect's iterations (each plan's: the arm's, a mobile base's path): past them the
  /// episode ends no-path, the same on every machine.
  int planning_iterations = 0;
  /// The planner's wall-clock safety net: reached before the iterations ran out, the episode
  /// ends plan-timeout (a machine too loaded or too slow for the plan, not a property of it).
  double planning_time_s = 0;
  double speed_fraction = 0;        ///< of each joint's URDF speed limit
  double max_acceleration_rad_per_s2 = 0;  ///< every joint
};

/// A whole parameter file (worlds/params/*.yaml): the robot's controller parameters and, beside
/// them, the approach's (`approach:`) and the simulated robot's faults (`faults:`), which are not
/// the controller's: the episode applies them.
struct ParameterFile : robot::ControllerParams {
  /// The approach from home (`approach:`); required by an episode that starts from home.
  std::optional<ApproachParams> approach;
  /// The simulated robot's sensor and actuator faults (`faults:`), applied by the episode.
  SensorFaults faults;
};

/// A static piece of furniture (a cabinet carcass, a wall, a table leg): one box or cylinder. It
/// collides with the robot.
struct FurnitureSpec {
  std::string name;
  Eigen::Isometry3d X_WF = Eigen::Isometry3d::Identity();  ///< the piece's frame F in W
  /// The shape; its X_LS is the shape's pose in F (identity for pieces read from a world file:
  /// a box centred on F, a cylinder along F's z axis).
  geometry::CollisionShape shape;
  /// An obstacle the robot's model lacks: the simulator has it, the robot's collision model
  /// (BuildCollisionWorld) and so its planner do not.
  bool unmodelled = false;
};

/// A one-degree-of-freedom mechanism: a moving body on a revolute, prismatic or continuous
/// (unlimited revolute: a crank) joint to the world. The joint coordinate is 0 when closed and
/// grows as it opens; for a crank it is the accumulated angle (it grows past 2 pi).
///
/// Frames: M is the moving body's frame at the closed state (for a `body` box, the box frame; for a
/// URDF mechanism, the moving link's frame). Shapes and mass properties are in M; the simulator
/// re-expresses them in the body's principal frame.
struct MechanismSpec {
  enum class Type { kRevolute, kPrismatic, kContinuous };
  std::string name;
  Type type = Type::kRevolute;
  std::string urdf_path;  ///< the URDF it came from (absolute), empty for a YAML body
  Eigen::Vector3d p_WA =
      Eigen::Vector3d::Zero();  ///< a point on the joint axis (revolute, continuous)
  Eigen::Vector3d axis_W = Eigen::Vector3d::UnitZ();  ///< unit; positive motion opens
  Eigen::Vector3d p_WH = Eigen::Vector3d::Zero();     ///< handle point, closed
  Eigen::Isometry3d X_WM = Eigen::Isometry3d::Identity();  ///< moving body frame M, closed
  /// The moving body's collision shapes, poses in M (X_LS is X_MS). At least one.
  std::vector<geometry::CollisionShape> shapes;
  /// The handle's own shape (a bar), pose in M, part of the moving body; none: the handle is a
  /// point on the body.
  std::optional<geometry::CollisionShape> handle_shape;
  /// Mass, centre of mass p_MC (p_LC) and inertia about it in M's axes (I_C_L); any symmetric
  /// positive definite tensor.
  geometry::Inertial inertial;
  double damping = 0;   ///< viscous, N m s/rad or N s/m
  double friction = 0;  ///< Coulomb, N m or N
  double spring_stiffness = 0;  ///< N m/rad or N/m, pulls towards closed
  double spring_preload = 0;    ///< N m or N at the closed position, towards closed
  /// Joint limits, rad or m (lower <= 0 < target <= upper); -inf and +inf for a crank.
  double lower = 0, upper = 0;
  // The task on this mechanism.
  double target = 0;        ///< opening to reach, rad or m (a crank's in rad, from turns)
  double time_limit_s = 0;  ///< simulated time allowed
  Eigen::Vector3d initial_direction_W = Eigen::Vector3d::UnitX();  ///< first guess, unit
  /// Where the robot starts for this task (the meaning of robot.base_pose: the arm's base, or a
  /// mobile robot's platform on the floor); none: the world's robot.base_pose.
  std::optional<Eigen::Isometry3d> robot_base_pose;

  bool rotates() const { return type != Type::kPrismatic; }
  /// The closed handle point's distance from the joint axis, m (a rotating joint's lever arm); 0
  /// for a slide.
  double handle_radius_m() const;
  /// The rigid motion in W that takes the moving body from closed to `opening` (rad or m): a
  /// rotation by `opening` about axis_W through p_WA (revolute, continuous) or a translation by
  /// `opening` along axis_W (prismatic). A point fixed to the body at p_W when closed is at
  /// OpeningMotion_W(opening) * p_W; the body frame at OpeningMotion_W(opening) * X_WM (X_WM_at).
  Eigen::Isometry3d OpeningMotion_W(double opening) const;
  /// The moving body frame M at `opening`, in W.
  Eigen::Isometry3d X_WM_at(double opening) const { return OpeningMotion_W(opening) * X_WM; }
  /// Makes the moving body one solid box of `size_m` (full edges) and `mass_kg`, frame M = the
  /// box frame X_WM (centre of mass at its centre).
  void SetBox(const Eigen::Vector3d& size_m, const Eigen::Isometry3d& X_WM_box, double mass_kg);
};
const char* ToString(MechanismSpec::Type type);  ///< "revolute", "prismatic", "continuous"

/// A whole world file.
struct WorldSpec {
  std::string path;  ///< the file it was read from
  Eigen::Vector3d gravity_W = Eigen::Vector3d(0, 0, -9.81);
  double time_step_s = 0;
  static constexpr int kDefaultSolverIterations = 10;
  /// Gauss-Seidel sweeps of the simulator's constraint solver a step (the grasp, stops, contacts).
  int solver_iterations = kDefaultSolverIterations;
  robot::RobotSpec robot;
  std::vector<FurnitureSpec> furniture;
  std::vector<MechanismSpec> mechanisms;
  ParameterFile params;  ///< from the parameter file the world names
  std::string params_path;
  /// The index of the mechanism called `name`, or nullopt.
  std::optional<int> FindMechanism(const std::string& name) const;
  /// The robot as it starts on mechanism `index`: robot, with the task's own base pose if it has
  /// one (X_WB, and a mobile robot's X_WP).
  robot::RobotSpec RobotForTask(int index) const;
};

}  // namespace ajar::config
