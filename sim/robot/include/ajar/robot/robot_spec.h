#pragma once
// The robot as a world file describes it (`robot:`, worlds/README.md): its model file, how its
// joints take commands, its platform and servo, where it stands. Plain structs: ajar::config
// reads them, the robot side takes them. Units SI; poses of the named thing in W.
#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ajar/controller/config_error.h"
#include "ajar/geometry/kinematic_chain.h"
#include "ajar/geometry/self_collision.h"

namespace ajar::robot {

/// How the robot's joints take commands.
enum class Actuation {
  kTorque,    ///< joint torques (the LWR under joint impedance control)
  kVelocity,  ///< joint velocities to a stiff servo (an industrial arm under admittance control)
};

/// An omnidirectional platform carrying the arm: planar x, y and yaw. The platform frame P sits on
/// the floor under the footprint's centre (z up); its shape and mass come from the robot's URDF.
struct MobileBaseSpec {
  std::string platform_link;  ///< the URDF link of the platform (the URDF's root)
  Eigen::Isometry3d X_WP =
      Eigen::Isometry3d::Identity();  ///< platform start pose (z = 0, yaw only)
  Eigen::Isometry3d X_PA =
      Eigen::Isometry3d::Identity();   ///< the arm's base on the platform (URDF)
  double max_speed_m_per_s = 0;        ///< floor-plane speed of P's origin
  double max_yaw_rate_rad_per_s = 0;
  double max_accel_m_per_s2 = 0;
  double max_yaw_accel_rad_per_s2 = 0;
  double max_force_N = 0;      ///< drive force of each planar axis (the simulated servo's bound)
  double max_torque_Nm = 0;    ///< drive torque about z
  /// Nothing when usable (every limit finite and > 0), else the first problem. (The base law
  /// takes the four motion limits: law_params.h's BaseLaw.)
  ConfigCheck Validate() const;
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
  ConfigCheck Validate() const;  ///< nothing when usable (every field finite and > 0)
};

/// A tool fixed to the arm (`robot.tool`, worlds/README.md): a hand the user brings or a shipped
/// one. It takes the place of every link the robot's URDF fixes below mount_link (the hand a
/// description may carry); its grasp link is the end-effector, and the hand the grasp spares.
struct ToolSpec {
  std::string model;       ///< the shipped tool's name ("parallel_jaw"), or empty for a URDF
  std::string mount_link;  ///< the robot's URDF link it is fixed to
  /// Its URDF (absolute), its root link's pose X_MT in mount_link's frame, its grasp link.
  geometry::ToolMount mount;
};

/// A robot: its model file and where it stands.
struct RobotSpec {
  std::string model;      ///< the shipped model's name ("lwr4"), or empty for a URDF path
  std::string urdf_path;  ///< absolute, resolved against the world file (or the shipped model's)
  std::string base_link;
  std::string ee_link;
  /// A tool on the arm; then the chain ends at tool->mount_link, and the tool's grasp link is E.
  std::optional<ToolSpec> tool;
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
  /// The robot's SRDF (absolute), whose <disable_collisions> join self_collision's; empty: none.
  std::string srdf_path;
  /// Which link pairs no self-collision check looks at, and why (geometry/self_collision.h),
  /// computed once when the world file is read; nullptr (a spec built in code): adjacent pairs
  /// only.
  std::shared_ptr<const geometry::SelfCollisionFilter> self_collision;
};

}  // namespace ajar::robot
