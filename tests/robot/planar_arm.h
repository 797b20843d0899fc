#pragma once
// The textbook planar arm for the robot side's tests: two unit links turning about z, each 1 kg
// with its COM at mid-length and 0.1 kg m^2 about z, the hand E at the tip of link 2. With gravity
// along -y of W (the arm in a vertical plane) its J, g(q) and M(q) are written down below by
// hand, so a test's expected torque or set-point is arithmetic, not a second model.
#include <Eigen/Core>
#include <cmath>

#include "ajar/controller/types.h"
#include "ajar/geometry/kinematic_chain.h"

namespace ajar::test_support {

// Limits +-2.5 rad, 30 N m and 2 rad/s per joint.
constexpr char kPlanarArmUrdf[] = R"(<robot name="planar">
  <link name="base"/>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="l1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="30" velocity="2"/>
  </joint>
  <link name="l1">
    <inertial><origin xyz="0.5 0 0"/><mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.1"/></inertial>
  </link>
  <joint name="j2" type="revolute">
    <parent link="l1"/><child link="l2"/>
    <origin xyz="1 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="30" velocity="2"/>
  </joint>
  <link name="l2">
    <inertial><origin xyz="0.5 0 0"/><mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.1"/></inertial>
  </link>
  <joint name="ee" type="fixed">
    <parent link="l2"/><child link="tip"/><origin xyz="1 0 0"/>
  </joint>
  <link name="tip"/>
</robot>)";

constexpr double kPlanarG = 9.81;  ///< |g|, m/s^2

inline geometry::KinematicChain PlanarArm() {
  return geometry::KinematicChain::FromUrdfString(kPlanarArmUrdf, "base", "tip", "planar.urdf");
}

/// Gravity along -y of W: the arm's plane is vertical.
inline Eigen::Vector3d PlanarGravity_W() { return Eigen::Vector3d(0, -kPlanarG, 0); }

inline controller::VectorJ Q2(double q1, double q2) {
  controller::VectorJ q(2);
  q << q1, q2;
  return q;
}

/// The hand E in the base frame: (c1 + c12, s1 + s12, 0).
inline Eigen::Vector3d PlanarHand_B(const controller::VectorJ& q) {
  return Eigen::Vector3d(std::cos(q[0]) + std::cos(q[0] + q[1]),
                         std::sin(q[0]) + std::sin(q[0] + q[1]), 0);
}

/// J_p of E in the base frame (3 x 2): [-s1 - s12, -s12; c1 + c12, c12; 0, 0].
inline Eigen::Matrix<double, 3, 2> PlanarJacobian_B(const controller::VectorJ& q) {
  const double s1 = std::sin(q[0]), c1 = std::cos(q[0]);
  const double s12 = std::sin(q[0] + q[1]), c12 = std::cos(q[0] + q[1]);
  Eigen::Matrix<double, 3, 2> J;
  J << -s1 - s12, -s12, c1 + c12, c12, 0, 0;
  return J;
}

/// M(q) with l = 1, l_c = 0.5, m = 1, I = 0.1: [1.7 + c2, 0.35 + 0.5 c2; 0.35 + 0.5 c2, 0.35].
inline Eigen::Matrix2d PlanarMassMatrix(const controller::VectorJ& q) {
  const double c2 = std::cos(q[1]);
  Eigen::Matrix2d M;
  M << 1.7 + c2, 0.35 + 0.5 * c2, 0.35 + 0.5 * c2, 0.35;
  return M;
}

/// g(q), the torques that hold the arm against gravity along -y of the base frame:
/// |g| (1.5 c1 + 0.5 c12, 0.5 c12).
inline Eigen::Vector2d PlanarGravityTorques(const controller::VectorJ& q) {
  const double c1 = std::cos(q[0]), c12 = std::cos(q[0] + q[1]);
  return kPlanarG * Eigen::Vector2d(1.5 * c1 + 0.5 * c12, 0.5 * c12);
}

}  // namespace ajar::test_support
