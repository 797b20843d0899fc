#pragma once
// The simulated world: one Bullet Featherstone scene (btMultiBodyDynamicsWorld) holding one arm,
// the mechanisms and static furniture, stepped at a fixed time step. This is the simulator's
// truth; the robot sees it only through Read*() (its encoders), the metrics through the rest.
//
// Bullet stays behind this interface (pimpl): nothing outside sim/src includes a Bullet header.
// Every Bullet object is owned here, in std::unique_ptrs, and released in reverse order.
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "ajar/config/world_spec.h"
#include "ajar/controller/types.h"
#include "ajar/geometry/kinematic_chain.h"
#include "ajar/geometry/platform.h"
#include "ajar/geometry/self_collision.h"

namespace ajar::physics {

using controller::VectorJ;

/// What the arm's encoders report.
struct ArmReading {
  VectorJ q;     ///< joint positions, rad (n x 1)
  VectorJ qdot;  ///< joint velocities, rad/s (n x 1)
};

/// A wrist force/torque sensor's reading (RobotState::f_S, m_S: the robot's push on what lies
/// beyond the sensor, in the sensor frame S, about S's origin).
struct WrenchReading {
  Eigen::Vector3d f_S = Eigen::Vector3d::Zero();  ///< N
  Eigen::Vector3d m_S = Eigen::Vector3d::Zero();  ///< N m
};

/// The platform's odometry: the planar pose of its frame P and its velocity, in W.
struct BaseReading {
  Eigen::Vector3d pose_W = Eigen::Vector3d::Zero();      ///< x, y (m), yaw (rad)
  Eigen::Vector3d velocity_W = Eigen::Vector3d::Zero();  ///< m/s, m/s, rad/s
};

/// A touching pair of bodies in the last step.
struct ContactReport {
  /// "arm/<link>", "base/<name>", "mechanism/<name>", "furniture/<name>": the world's own names,
  /// valid while it lives.
  std::string_view body_a, body_b;
  double normal_force_N = 0;  ///< summed over the pair's contact points
};

/// Ground truth of one mechanism.
struct MechanismState {
  double q = 0;     ///< opening, rad or m (0 closed; a crank's accumulated angle, past 2 pi)
  double qdot = 0;  ///< rad/s or m/s
  Eigen::Vector3d p_WH = Eigen::Vector3d::Zero();  ///< handle point
  /// Unit tangent of the handle's path in the opening direction (the constraint the robot must
  /// discover): axis x (p_WH - p_WA) for a revolute or continuous joint, the axis for a prismatic
  /// one.
  Eigen::Vector3d tangent_W = Eigen::Vector3d::UnitX();
};

class BulletWorld {
 public:
  // solver_iterations: the constraint solver's sweeps a step (config::WorldSpec's).
  BulletWorld(const Eigen::Vector3d& gravity_W, double time_step_s,
              int solver_iterations = config::WorldSpec::kDefaultSolverIterations);
  ~BulletWorld();
  BulletWorld(const BulletWorld&) = delete;
  BulletWorld& operator=(const BulletWorld&) = delete;

  /// Builds the arm from its model (the same URDF the robot believes in), base at X_WB, joints at
  /// q0. Torque-controlled: no motors, no link damping, no hidden velocity clamp; joint limits are
  /// hard stops. Throws geometry::ModelError if a link's inertia is not diagonal in its frame.
  void AddArm(const geometry::KinematicChain& chain, const Eigen::Isometry3d& X_WB,
              const VectorJ& q0);
  /// The same arm mounted on an omnidirectional platform (`platform` from the robot's URDF) whose
  /// frame P starts at base.X_WP: three stiff drives (x, y in W, yaw) under velocity targets
  /// (SetBaseVelocity), each bounded by base.max_force_N / max_torque_Nm, carry the platform
  /// (its footprint collides with furniture and mechanisms), the arm's base sits at X_PA on it.
  /// The floor is not simulated: the drives hold the platform level.
  void AddMobileArm(const geometry::KinematicChain& chain, const geometry::PlatformModel& platform,
                    const robot::MobileBaseSpec& base, const VectorJ& q0);
  /// Lets the arm's links collide with each other, the pairs `filter` checks (the robot's own
  /// filter: the same pairs its planner checks; the others pass through each other). Without it
  /// the arm passes through itself. Call after AddArm or AddMobileArm (again: replaces the pairs).
  /// Allocates the pairs' storage here: a step in which two of them come near or touch takes
  /// nothing from the heap (while Bullet's pools of 512 manifolds and algorithms last).
  void SetArmSelfCollision(const geometry::KinematicChain& chain,
                           const geometry::SelfCollisionFilter& filter);
  /// Gives the arm a wrist force/torque sensor with frame S at payload.X_LS in the last link; the
  /// payload (hand) beyond it is payload.inertial_S. ReadWrench() then reports, each step, the
  /// wrench that holds the payload: grasp force, hand contacts, weight and inertia (linear
  /// acceleration by finite differences; the hand's rotational inertia is neglected).
  void AddWristSensor(const geometry::Payload& payload);
  /// Adds a mechanism (closed); returns its index. Its moving link's frame is the principal frame
  /// of spec.inertial (Bullet needs a diagonal inertia); a continuous joint gets no limit.
  int AddMechanism(const config::MechanismSpec& spec);
  void AddFurniture(const config::FurnitureSpec& spec);

  /// Closes the grasp: a point constraint between the arm's end-effector point and the handle of
  /// mechanism `index`, free in rotation (a caging grasp). The hand's last links stop colliding
  /// with that mechanism's body (OpenHandAround).
  void Grasp(int mechanism_index);

  /// The hand opens around the handle of mechanism `index` (before it grasps it at the end of an
  /// approach): the arm's last two links stop colliding with that mechanism's body, for good.
  void OpenHandAround(int mechanism_index);

  /// Opens the grasp (the hand lets go of the handle; no-op without one). The hand keeps ignoring
  /// the body it held, so letting go does not throw the two apart.
  void ReleaseGrasp();
  bool grasping() const;

  /// Joint torques for the next step (n x 1, N m). Cleared after each step.
  void SetArmTorques(const VectorJ& tau_Nm);
  /// The platform's velocity target for the next steps (W: m/s, m/s, rad/s), held until changed.
  void SetBaseVelocity(const Eigen::Vector3d& velocity_W);
  /// Advances one fixed time step (stepSimulation(dt, 0): exactly one internal step).
  void Step();
  double time_s() const;
  double time_step_s() const;

  ArmReading ReadArm() const;
  WrenchReading ReadWrench() const;  ///< zero without AddWristSensor()
  BaseReading ReadBase() const;      ///< zero pose for a stationary arm
  /// The platform frame P in W (truth); identity for a stationary arm.
  Eigen::Isometry3d PlatformPose() const;
  MechanismState ReadMechanism(int index) const;
  /// Force the robot applies to the handle through the grasp in the last step, N, in W.
  Eigen::Vector3d GraspForce_W() const;
  /// Distance between the end-effector point and the handle point, m (the grasp's violation).
  double GraspError_m() const;
  /// Every pair of bodies in contact after the last step (the grasp is not a contact), two links
  /// of the arm too. The list is the world's, refilled by each call (room for as many pairs as
  /// Bullet's manifold pool holds is made once: a step's call allocates nothing).
  const std::vector<ContactReport>& Contacts() const;
  /// Pose of arm link `index` (0 = base, as in the chain) as Bullet reports it.
  Eigen::Isometry3d ArmLinkPose(int index) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ajar::physics
