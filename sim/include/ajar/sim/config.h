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
#include "ajar/controller/joint_setpoint.h"

namespace ajar::sim {

/// Which set-point law drives the arm.
enum class ControllerKind {
  kJoint,   ///< eqs. (6)-(7), the paper's joint-compliance law
  kFollow,  ///< the baseline: Cartesian set-point along the estimate, q_d by IK (Jain & Kemp)
};
const char* ToString(ControllerKind kind);
std::optional<ControllerKind> ControllerKindFromString(const std::string& name);

/// The controller parameter set (worlds/params/*.yaml). One set serves every world.
struct ControllerParams {
  controller::ConstraintEstimatorParams estimator;
  controller::JointSetpointParams joint;    ///< eqs. (6)-(7)
  controller::FollowSetpointParams follow;  ///< baseline
  double stiffness_Nm_per_rad = 0;          ///< K_q, the same on every joint
  double damping_ratio = 0;                 ///< zeta of the impedance law
  double setpoint_limit_margin_rad = 0;     ///< q_d stays this far inside the joint limits
  /// Start-up search of the joint law (ajar's addition; the baseline follows the paper without it).
  controller::DirectionSearchParams startup_search;
};

/// A robot: its model file and where it stands.
struct RobotSpec {
  std::string urdf_path;  ///< absolute, resolved against the world file
  std::string base_link;
  std::string ee_link;
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  std::vector<double> seed_posture_rad;  ///< IK seed for the grasped start (n values)
};

/// A static box of furniture (a cabinet carcass, a wall). It collides with the robot.
struct FurnitureSpec {
  std::string name;
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();  ///< full edge lengths
  Eigen::Isometry3d X_WF = Eigen::Isometry3d::Identity();  ///< box centre and orientation
};

/// A one-degree-of-freedom mechanism: a moving body (a box) on a revolute or prismatic joint to
/// the world. The joint coordinate is 0 when closed and grows as it opens.
struct MechanismSpec {
  enum class Type { kRevolute, kPrismatic };
  std::string name;
  Type type = Type::kRevolute;
  Eigen::Vector3d p_WA = Eigen::Vector3d::Zero();     ///< a point on the joint axis (revolute)
  Eigen::Vector3d axis_W = Eigen::Vector3d::UnitZ();  ///< unit; positive motion opens
  Eigen::Vector3d p_WH = Eigen::Vector3d::Zero();     ///< handle point, closed
  Eigen::Vector3d body_size_m = Eigen::Vector3d::Zero();  ///< moving body box, full edges
  Eigen::Isometry3d X_WM = Eigen::Isometry3d::Identity();  ///< moving body box pose, closed
  double mass_kg = 0;
  double damping = 0;   ///< viscous, N m s/rad or N s/m
  double friction = 0;  ///< Coulomb, N m or N
  double spring_stiffness = 0;  ///< N m/rad or N/m, pulls towards closed
  double spring_preload = 0;    ///< N m or N at the closed position, towards closed
  double lower = 0, upper = 0;  ///< joint limits, rad or m (lower <= 0 < target <= upper)
  // The task on this mechanism.
  double target = 0;        ///< opening to reach, rad or m
  double time_limit_s = 0;  ///< simulated time allowed
  Eigen::Vector3d initial_direction_W = Eigen::Vector3d::UnitX();  ///< first guess, unit
};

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
};

}  // namespace ajar::sim
