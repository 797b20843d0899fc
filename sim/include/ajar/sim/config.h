#pragma once
// Plain configuration structs, read from world and parameter files (world_file.h) and validated
// once there. Units SI, frames as in ajar/controller/types.h; every pose is of the named thing in
// the world frame W unless its name says otherwise. There are no defaults here: every value comes
// from a file.
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "ajar/controller/constraint_estimator.h"
#include "ajar/controller/direction_search.h"
#include "ajar/controller/follow_setpoint.h"
#include "ajar/controller/admittance.h"
#include "ajar/controller/cartesian_setpoint.h"
#include "ajar/controller/joint_setpoint.h"
#include "ajar/controller/mobile_base.h"
#include "ajar/controller/stall_monitor.h"
#include "ajar/geometry/base_zone.h"
#include "ajar/geometry/kinematic_chain.h"

namespace ajar::sim {

/// Which set-point law drives the arm.
enum class ControllerKind {
  kJoint,   ///< eqs. (6)-(7), the paper's joint-compliance law
  kFollow,  ///< the baseline: Cartesian set-point along the estimate, q_d by IK (Jain & Kemp)
  kCartesian,  ///< eqs. (4)-(5) on an admittance-controlled arm's p_d (the mobile manipulator)
};
const char* ToString(ControllerKind kind);
std::optional<ControllerKind> ControllerKindFromString(const std::string& name);

/// The mobile manipulator's controller (Sec. 2.3 and 3.1): admittance from the wrist force/torque
/// sensor around a Cartesian set-point moved by eqs. (4)-(5), and the base law of Sec. 2.3.
struct MobileControllerParams {
  controller::AdmittanceParams admittance;             ///< eq. (3)
  controller::CartesianSetpointParams cartesian;       ///< eqs. (4)-(5) on p_d
  controller::ForceLimitParams force_limit;            ///< on f_hat = K_p (p_d - p)
  /// The arm tracks the admittance frame C: its translational command is C's velocity plus this
  /// gain times the hand's position error to C (1/s).
  double tracking_gain_per_s = 0;
  double max_tracking_error_m = 0;  ///< C is kept this close to the hand (> 0)
  double max_speed_m_per_s = 0;     ///< the hand's commanded speed, at most (> 0)
  double max_rate_rad_per_s = 0;    ///< the hand's commanded angular rate, at most (> 0)
  bool base_enabled = false;  ///< false: the base holds still (the arm alone)
  controller::BaseLawParams base;                      ///< Sec. 2.3: eq. (9) gradient + zone field
  geometry::BaseZoneParams zone;                       ///< the critical zone around the platform
};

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
  int control_delay_cycles = 0;          ///< the controller sees the sensors this many cycles late
  /// The motors deliver at most this share of the model's effort limits (1: what the URDF says).
  double torque_limit_scale = 1;
  bool any() const {
    return encoder_noise_rad > 0 || encoder_resolution_rad > 0 || velocity_noise_rad_per_s > 0 ||
           ft_force_noise_N > 0 || ft_torque_noise_Nm > 0 || ft_force_bias_N > 0 ||
           ft_torque_bias_Nm > 0 || control_delay_cycles > 0 || torque_limit_scale < 1;
  }
};

/// The controller parameter set (worlds/params/*.yaml). One set serves every world.
/// The approach from home (`approach:`): what the planner keeps clear and how fast the arm moves
/// (geometry::ApproachOptions; the rest of its settings are sim::StartApproachOptions's own).
struct ApproachParams {
  double standoff_m = 0;            ///< the pre-grasp: the hand this far back from the handle
  double world_clearance_m = 0;     ///< the planned path: arm vs the robot's model of the world
  double self_clearance_m = 0;      ///< between non-adjacent links
  double grasp_clearance_m = 0;     ///< the grasp line: arm vs all but the target mechanism
  double motion_resolution_rad = 0; ///< joint-space step between checked states
  double planning_time_s = 0;       ///< RRTConnect's limit: beyond it the episode ends no-path
  double speed_fraction = 0;        ///< of each joint's URDF speed limit
  double max_acceleration_rad_per_s2 = 0;  ///< every joint
};

struct ControllerParams {
  controller::ConstraintEstimatorParams estimator;
  controller::JointSetpointParams joint;    ///< eqs. (6)-(7)
  controller::FollowSetpointParams follow;  ///< baseline
  double stiffness_Nm_per_rad = 0;          ///< K_q, the same on every joint
  double damping_ratio = 0;                 ///< zeta of the impedance law
  double setpoint_limit_margin_rad = 0;     ///< q_d stays this far inside the joint limits
  /// Start-up search of the joint law (ajar's addition; the baseline follows the paper without it).
  controller::DirectionSearchParams startup_search;
  /// When the robot gives up (ajar's addition): the hand not moving for give_up.time_s with the
  /// force at its limit (`blocked`) or the set-point at a joint limit (`at-limit`). Its
  /// stall_scale is startup_search's.
  controller::StallMonitorParams give_up;
  /// The mobile manipulator's section (`mobile:`); required by a world whose robot has a base.
  std::optional<MobileControllerParams> mobile;
  /// The approach from home (`approach:`); required by an episode that starts from home.
  std::optional<ApproachParams> approach;
  /// The simulated robot's sensor and actuator faults (`faults:`), applied by the episode.
  SensorFaults faults;
};

/// How the robot's joints take commands.
enum class Actuation {
  kTorque,    ///< joint torques (the LWR under joint impedance control)
  kVelocity,  ///< joint velocities to a stiff servo (an industrial arm under admittance control)
};

/// An omnidirectional platform carrying the arm: planar x, y and yaw. The platform frame P sits on
/// the floor under the footprint's centre (z up); its shape and mass come from the robot's URDF.
struct MobileBaseSpec {
  std::string platform_link;  ///< the URDF link of the platform (the URDF's root)
  Eigen::Isometry3d X_WP = Eigen::Isometry3d::Identity();  ///< platform start pose (z = 0, yaw only)
  Eigen::Isometry3d X_PA = Eigen::Isometry3d::Identity();  ///< the arm's base on the platform (URDF)
  double max_speed_m_per_s = 0;        ///< floor-plane speed of P's origin
  double max_yaw_rate_rad_per_s = 0;
  double max_accel_m_per_s2 = 0;
  double max_yaw_accel_rad_per_s2 = 0;
  double max_force_N = 0;      ///< drive force of each planar axis (the simulated servo's bound)
  double max_torque_Nm = 0;    ///< drive torque about z
};

/// The stiff joint servo of a velocity-controlled arm (the robot's own low-level control): it
/// integrates the velocity command into a reference q_ref and tracks it by computed torque,
///   tau = M(q) (w^2 (q_ref - q) + 2 zeta w (qdot_cmd - qdot)) + g(q),  w = 2 pi bandwidth,
/// so every joint's tracking error decays like a spring-damper of that bandwidth whatever its
/// inertia; q_ref is held within max_tracking_error of q (a real servo's following-error bound).
struct JointServoSpec {
  double bandwidth_hz = 0;
  double damping_ratio = 0;
  double max_tracking_error_rad = 0;
};

/// A robot: its model file and where it stands.
struct RobotSpec {
  std::string model;      ///< the shipped model's name ("lwr4"), or empty for a URDF path
  std::string urdf_path;  ///< absolute, resolved against the world file (or the shipped model's)
  std::string base_link;
  std::string ee_link;
  Actuation actuation = Actuation::kTorque;
  /// The URDF link whose frame is the wrist force/torque sensor's S; empty: no sensor.
  std::string ft_sensor_link;
  /// The arm base's start pose: given in the world file for a stationary arm; for a mobile one
  /// X_WP * X_PA, the platform's start pose times the arm mount from the URDF.
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  std::optional<MobileBaseSpec> mobile_base;
  JointServoSpec servo;  ///< Actuation::kVelocity only
  /// The hand's grasp lets go above this force (a caging grasp holds only so much); none: it
  /// holds any force.
  std::optional<double> grasp_max_force_N;
  std::vector<double> seed_posture_rad;  ///< IK seed for the grasped start (n values)
  /// Where the arm stands when an episode starts from home (n values, rad): the approach is planned
  /// from here (sim/approach.h). Absent: the world has no home start.
  std::optional<std::vector<double>> home_rad;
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
  Eigen::Vector3d p_WA = Eigen::Vector3d::Zero();     ///< a point on the joint axis (revolute, continuous)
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
  RobotSpec robot;
  std::vector<FurnitureSpec> furniture;
  std::vector<MechanismSpec> mechanisms;
  ControllerParams params;  ///< from the parameter file the world names
  std::string params_path;
  /// The index of the mechanism called `name`, or nullopt.
  std::optional<int> FindMechanism(const std::string& name) const;
  /// The robot as it starts on mechanism `index`: robot, with the task's own base pose if it has
  /// one (X_WB, and a mobile robot's X_WP).
  RobotSpec RobotForTask(int index) const;
};

}  // namespace ajar::sim
