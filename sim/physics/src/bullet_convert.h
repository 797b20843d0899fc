#pragma once
// Bullet at ajar's boundary (private to sim/physics/src): conversions between Eigen's frame-named
// types and Bullet's, the collision groups, and the link inertia Bullet can take.
#include <btBulletDynamicsCommon.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>

#include "ajar/geometry/kinematic_chain.h"

namespace ajar::physics::internal {

// Collision groups: the arm meets furniture and mechanisms; mechanisms and furniture do not meet
// each other (their joints already hold them, and a closed door may touch its carcass).
inline constexpr int kGroupArm = 1 << 6;
inline constexpr int kGroupMechanism = 1 << 7;
inline constexpr int kGroupFurniture = 1 << 8;


inline btVector3 ToBt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
inline Eigen::Vector3d ToEigen(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }
inline btQuaternion ToBtQuat(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return btQuaternion(q.x(), q.y(), q.z(), q.w());
}
inline btTransform ToBtTransform(const Eigen::Isometry3d& X) {
  return btTransform(ToBtQuat(X.linear()), ToBt(Eigen::Vector3d(X.translation())));
}
inline Eigen::Isometry3d ToEigen(const btTransform& X) {
  const btQuaternion q = X.getRotation();
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).toRotationMatrix();
  out.translation() = ToEigen(X.getOrigin());
  return out;
}

// Bullet puts a link's frame B at its centre of mass on the principal axes of its inertia.
struct BulletLinkFrame {
  Eigen::Isometry3d X_LB = Eigen::Isometry3d::Identity();
  btVector3 inertia{0, 0, 0};  // about B's axes, kg m^2
};

// B on the eigenvectors of the inertia about the centre of mass, right-handed, whatever the
// tensor (a mechanism's body: its frame M is the file's, its inertia anything).
inline BulletLinkFrame EigenFrame(const geometry::Inertial& inertial) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> principal(inertial.I_C_L);
  BulletLinkFrame out;
  out.X_LB.linear() = principal.eigenvectors();
  if (out.X_LB.linear().determinant() < 0) out.X_LB.linear().col(2) *= -1.0;
  out.X_LB.translation() = inertial.p_LC;
  out.inertia = ToBt(Eigen::Vector3d(principal.eigenvalues()));
  return out;
}

// B for a chain link (frame L): an inertia diagonal in L (to 1e-6 of its size) keeps L's axes,
// its diagonal taken as it is; any other is EigenFrame (a URDF's rotated <inertial> origin,
// off-diagonal products).
inline BulletLinkFrame PrincipalFrame(const geometry::Inertial& inertial) {
  const Eigen::Matrix3d& I = inertial.I_C_L;
  const double off = I(0, 1) * I(0, 1) + I(0, 2) * I(0, 2) + I(1, 2) * I(1, 2);
  if (off > 1e-12 * std::max(1e-12, I.squaredNorm())) return EigenFrame(inertial);
  BulletLinkFrame out;
  out.X_LB.translation() = inertial.p_LC;
  out.inertia = btVector3(I(0, 0), I(1, 1), I(2, 2));
  return out;
}

}  // namespace ajar::physics::internal
