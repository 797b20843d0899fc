#pragma once
// A serial kinematic chain read from URDF: the robot's own model of itself (its belief, not the
// simulator's truth). Model/data split after Pinocchio: KinematicChain is immutable after loading;
// KinematicsData is the workspace one evaluation writes, allocated once.
//
// Frames: B is the chain's base link frame, L_i the frame of link i (= the URDF child frame of its
// joint), E the end-effector frame (the tip link's frame). Link 0 is the base; link i+1 is the child
// of movable joint i. Fixed URDF joints are merged into their parent link (inertias combined,
// collision shapes carried over); so are links fixed to a chain link off the base-tip path.
// Units SI, conventions in ajar/controller/types.h.
#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "ajar/controller/config_error.h"
#include "ajar/controller/types.h"
#include "ajar/geometry/convex_hull.h"

namespace ajar::geometry {

using controller::Jacobian6;
using controller::JointLimits;
using controller::MatrixJ;
using controller::VectorJ;

enum class JointType { kRevolute, kPrismatic };

/// Mass properties of one link.
struct Inertial {
  double mass_kg = 0;
  Eigen::Vector3d p_LC = Eigen::Vector3d::Zero();  ///< centre of mass C in the link frame L, m
  Eigen::Matrix3d I_C_L = Eigen::Matrix3d::Zero();  ///< inertia about C, in L's axes, kg m^2
};

/// A collision shape attached to a link: a primitive, or the convex hull of a mesh.
struct CollisionShape {
  enum class Kind { kBox, kCylinder, kSphere, kConvex };
  Kind kind = Kind::kBox;
  Eigen::Isometry3d X_LS = Eigen::Isometry3d::Identity();  ///< shape frame S in link frame L
  Eigen::Vector3d box_size_m = Eigen::Vector3d::Zero();     ///< kBox: full edge lengths
  double radius_m = 0;                                      ///< kCylinder, kSphere
  double length_m = 0;                                      ///< kCylinder: along S's z axis
  /// kConvex: the hull (vertices in S, the URDF's scale applied), shared by every copy.
  std::shared_ptr<const ConvexHull> hull;
  std::string mesh_file;  ///< kConvex: the mesh file it is the hull of (absolute path)
};

struct ChainLink {
  std::string name;
  Inertial inertial;
  std::vector<CollisionShape> collisions;
};

struct ChainJoint {
  std::string name;
  JointType type = JointType::kRevolute;
  /// Pose of this joint's frame (= child link frame at q = 0) in the parent link frame.
  Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis_J = Eigen::Vector3d::UnitZ();  ///< unit axis in the joint frame
  double lower = 0, upper = 0;  ///< position limits, rad or m
  double velocity_limit = 0;    ///< rad/s or m/s
  double effort_limit = 0;      ///< N m or N
};

/// A URDF link folded into a chain link: the chain link's own URDF link, and every link fixed to it
/// (on the way to the next movable joint or off it), each with its own frame and mass.
struct MergedLink {
  std::string name;    ///< the URDF link's name
  int link_index = 0;  ///< the chain link it is part of (KinematicChain::links())
  /// Index in KinematicChain::merged_links() of the URDF link it hangs from by a fixed joint; -1
  /// for the chain link's own URDF link (the child of a movable joint, or the base).
  int parent = -1;
  Eigen::Isometry3d X_LF = Eigen::Isometry3d::Identity();  ///< its frame F in the chain link's L
  Inertial inertial_F;  ///< its own <inertial> (zero mass without one); p_LC and I_C_L in F
};

/// What a frame S of a chain link carries: a wrist force/torque sensor measures the wrench that
/// holds everything beyond it (the hand), so it must subtract that payload's weight and inertia.
struct Payload {
  int link_index = 0;  ///< the chain link L that S is fixed to
  Eigen::Isometry3d X_LS = Eigen::Isometry3d::Identity();  ///< the frame S in L
  /// The combined mass of the URDF link S and every URDF link fixed below it, its centre of mass
  /// (the field p_LC is p_SC here) and its inertia about that centre (I_C_L is I_C_S): both in S.
  Inertial inertial_S;
};

/// A tool fixed to a chain's tip link M (a world file's robot.tool): the root link T of its URDF
/// sits at X_MT in M's frame, its links join the chain's last link, and the frame of its link
/// `grasp_link` is the end-effector E. A tool is rigid: joints inside it (fingers) are held at
/// their zero.
struct ToolMount {
  std::string urdf_path;
  Eigen::Isometry3d X_MT = Eigen::Isometry3d::Identity();
  std::string grasp_link;
};

class KinematicChain {
 public:
  /// Reads the chain from `base_link` to `tip_link` of a URDF file. Throws ajar::geometry::
  /// ModelError naming the file and what is wrong (unparsable, missing link, no movable joint,
  /// more than kMaxJoints movable joints, a continuous joint, a mesh file that is missing or
  /// unreadable...).
  static KinematicChain FromUrdfFile(const std::string& path, const std::string& base_link,
                                     const std::string& tip_link);
  /// The same from URDF text; `source_name` stands for the file in messages.
  static KinematicChain FromUrdfString(const std::string& urdf, const std::string& base_link,
                                       const std::string& tip_link,
                                       const std::string& source_name);
  /// The chain from `base_link` to `mount_link` of the URDF at `path`, wearing `tool`: the tool
  /// takes the place of every link the URDF fixes below mount_link (the hand a description
  /// carries). Throws ModelError naming the robot's or the tool's file (a tool link named as a
  /// robot link, a grasp link not in the tool, a floating or planar joint in it...).
  static KinematicChain FromUrdfFileWithTool(const std::string& path, const std::string& base_link,
                                             const std::string& mount_link, const ToolMount& tool);

  int num_joints() const { return static_cast<int>(joints_.size()); }
  const std::vector<ChainJoint>& joints() const { return joints_; }
  /// num_joints() + 1 links: links()[0] is the base, links()[i + 1] the child of joint i.
  const std::vector<ChainLink>& links() const { return links_; }
  /// Pose of the end-effector frame E in the last link's frame (fixed joints after the last
  /// movable joint).
  const Eigen::Isometry3d& X_LE() const { return X_LE_; }
  JointLimits limits() const;
  VectorJ effort_limits() const;
  VectorJ velocity_limits() const;

  /// Every URDF link merged into the chain's links, parents before their children; links()[i]'s
  /// own URDF link is the first entry with link_index i.
  const std::vector<MergedLink>& merged_links() const { return merged_; }
  /// The chain link that carries URDF link `urdf_link` and the pose X_LF of its frame in that
  /// link's frame; nullopt if the link is not part of this chain.
  std::optional<std::pair<int, Eigen::Isometry3d>> FindFrame(const std::string& urdf_link) const;
  /// The mass beyond the frame of URDF link `urdf_link` (S): that link and every URDF link fixed
  /// below it, as the chain models them (movable side branches are not part of the chain).
  /// nullopt if the link is not part of this chain or a movable joint of the chain lies below it
  /// (then what it carries is not rigid).
  std::optional<Payload> PayloadBeyond(const std::string& urdf_link) const;

 private:
  // FromUrdfString; with `merge_below_tip` false, the links fixed below the tip are left out.
  static KinematicChain Read(const std::string& urdf, const std::string& base_link,
                             const std::string& tip_link, const std::string& source_name,
                             bool merge_below_tip);
  // Fixes `tool` to the last link at the tip's frame (X_LE) and makes its grasp link E.
  void AttachTool(const ToolMount& tool);

  std::vector<ChainJoint> joints_;
  std::vector<ChainLink> links_;
  Eigen::Isometry3d X_LE_ = Eigen::Isometry3d::Identity();
  std::vector<MergedLink> merged_;
  std::vector<int> joint_parent_;  // per movable joint: its URDF parent link's index in merged_
};

/// Thrown when a robot or mechanism model (a URDF) cannot be read: unusable input like any
/// other, so a ConfigError (one type to catch); its file() is the model's.
class ModelError : public ConfigError {
 public:
  using ConfigError::ConfigError;
  /// `what` is wrong with the model file `path`: "<path>: <what>".
  ModelError(const std::string& path, const std::string& what);
};

/// Workspace of one evaluation. Construct once per chain (allocates); the functions below then
/// never allocate.
struct KinematicsData {
  explicit KinematicsData(const KinematicChain& chain);
  std::vector<Eigen::Isometry3d> X_WL;  ///< pose of every link frame in W (num_joints + 1)
  std::vector<Eigen::Vector3d> p_WJ;    ///< origin of every joint frame in W (num_joints)
  std::vector<Eigen::Vector3d> a_WJ;    ///< unit axis of every joint in W (num_joints)
  std::vector<Eigen::Vector3d> p_WC;    ///< centre of mass of every link in W (num_joints + 1)
  Eigen::Isometry3d X_WE = Eigen::Isometry3d::Identity();  ///< end-effector pose
};

/// Forward kinematics at q (num_joints x 1) with the base at X_WB; fills every field of data.
void ForwardKinematics(const KinematicChain& chain, const Eigen::Isometry3d& X_WB,
                       const VectorJ& q, KinematicsData* data);

/// Geometric Jacobian J_WE (6 x n) of the end-effector point E, [v; w] in W, at the
/// configuration of the last ForwardKinematics call.
void EndEffectorJacobian(const KinematicChain& chain, const KinematicsData& data, Jacobian6* J_WE);

/// Jacobian of an arbitrary point P fixed to link `link_index` (0..n; 0, the base, gives zeros) at
/// position p_WP (in W): only joints 0..link_index-1 move it.
void PointJacobian(const KinematicChain& chain, const KinematicsData& data, int link_index,
                   const Eigen::Vector3d& p_WP, Jacobian6* J_WP);

/// g(q): the joint torques that hold the arm still against gravity g_W (m/s^2, in W), so a
/// controller adds them: tau_g = -sum_k J_Ck^T m_k g_W.
void GravityTorques(const KinematicChain& chain, const KinematicsData& data,
                    const Eigen::Vector3d& g_W, VectorJ* tau_g);

/// Joint-space mass matrix M(q) (n x n, SPD): sum_k m_k J_vCk^T J_vCk + J_wk^T R I_k R^T J_wk.
void MassMatrix(const KinematicChain& chain, const KinematicsData& data, MatrixJ* M);

}  // namespace ajar::geometry
