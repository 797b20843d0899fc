// Forward kinematics, Jacobians, gravity torques and the mass matrix of a serial chain.
// Everything after KinematicsData's constructor runs in a control cycle: no allocation (only
// fixed-size Eigen types and the fixed-capacity VectorJ/MatrixJ/Jacobian6), no exceptions.
#include <Eigen/Geometry>
#include <array>
#include <cassert>

#include "ajar/geometry/kinematic_chain.h"

namespace ajar::geometry {

ModelError::ModelError(const std::string& path, const std::string& what)
    : ConfigError(path, 0, ConfigProblem{"", "", "a usable URDF", what}) {}

JointLimits KinematicChain::limits() const {
  JointLimits out;
  out.lower.resize(num_joints());
  out.upper.resize(num_joints());
  for (int i = 0; i < num_joints(); ++i) {
    out.lower(i) = joints_[static_cast<std::size_t>(i)].lower;
    out.upper(i) = joints_[static_cast<std::size_t>(i)].upper;
  }
  return out;
}

VectorJ KinematicChain::effort_limits() const {
  VectorJ out(num_joints());
  for (int i = 0; i < num_joints(); ++i) out(i) = joints_[static_cast<std::size_t>(i)].effort_limit;
  return out;
}

VectorJ KinematicChain::velocity_limits() const {
  VectorJ out(num_joints());
  for (int i = 0; i < num_joints(); ++i) {
    out(i) = joints_[static_cast<std::size_t>(i)].velocity_limit;
  }
  return out;
}

KinematicsData::KinematicsData(const KinematicChain& chain)
    : X_WL(static_cast<std::size_t>(chain.num_joints()) + 1, Eigen::Isometry3d::Identity()),
      p_WJ(static_cast<std::size_t>(chain.num_joints()), Eigen::Vector3d::Zero()),
      a_WJ(static_cast<std::size_t>(chain.num_joints()), Eigen::Vector3d::UnitZ()),
      p_WC(static_cast<std::size_t>(chain.num_joints()) + 1, Eigen::Vector3d::Zero()) {}

namespace {

std::size_t Index(int i) { return static_cast<std::size_t>(i); }

// Velocity of a point at p_WP per unit rate of joint j (column j of the translational Jacobian).
Eigen::Vector3d LinearColumn(const KinematicChain& chain, const KinematicsData& data, int j,
                             const Eigen::Vector3d& p_WP) {
  const Eigen::Vector3d& a = data.a_WJ[Index(j)];
  if (chain.joints()[Index(j)].type == JointType::kPrismatic) return a;
  return a.cross(p_WP - data.p_WJ[Index(j)]);
}

// Angular velocity per unit rate of joint j (column j of the rotational Jacobian).
Eigen::Vector3d AngularColumn(const KinematicChain& chain, const KinematicsData& data, int j) {
  if (chain.joints()[Index(j)].type == JointType::kPrismatic) return Eigen::Vector3d::Zero();
  return data.a_WJ[Index(j)];
}

}  // namespace

void ForwardKinematics(const KinematicChain& chain, const Eigen::Isometry3d& X_WB,
                       const VectorJ& q, KinematicsData* data) {
  const int n = chain.num_joints();
  assert(q.size() == n);
  assert(data->X_WL.size() == Index(n) + 1);
  data->X_WL[0] = X_WB;
  for (int i = 0; i < n; ++i) {
    const ChainJoint& joint = chain.joints()[Index(i)];
    const Eigen::Isometry3d X_WJ = data->X_WL[Index(i)] * joint.X_PJ;
    const Eigen::Vector3d a_WJ = X_WJ.linear() * joint.axis_J;
    data->p_WJ[Index(i)] = X_WJ.translation();
    data->a_WJ[Index(i)] = a_WJ;
    Eigen::Isometry3d& X_WL = data->X_WL[Index(i) + 1];
    if (joint.type == JointType::kRevolute) {
      X_WL.linear() = X_WJ.linear() * Eigen::AngleAxisd(q(i), joint.axis_J).toRotationMatrix();
      X_WL.translation() = X_WJ.translation();
    } else {
      X_WL.linear() = X_WJ.linear();
      X_WL.translation() = X_WJ.translation() + q(i) * a_WJ;
    }
  }
  for (int k = 0; k <= n; ++k) {
    data->p_WC[Index(k)] = data->X_WL[Index(k)] * chain.links()[Index(k)].inertial.p_LC;
  }
  data->X_WE = data->X_WL[Index(n)] * chain.X_LE();
}

void EndEffectorJacobian(const KinematicChain& chain, const KinematicsData& data,
                         Jacobian6* J_WE) {
  PointJacobian(chain, data, chain.num_joints(), data.X_WE.translation(), J_WE);
}

void PointJacobian(const KinematicChain& chain, const KinematicsData& data, int link_index,
                   const Eigen::Vector3d& p_WP, Jacobian6* J_WP) {
  const int n = chain.num_joints();
  assert(link_index >= 0 && link_index <= n);
  J_WP->setZero(6, n);
  // Only the joints between the base and link `link_index` move a point fixed to it.
  for (int j = 0; j < link_index; ++j) {
    J_WP->col(j).head<3>() = LinearColumn(chain, data, j, p_WP);
    J_WP->col(j).tail<3>() = AngularColumn(chain, data, j);
  }
}

void GravityTorques(const KinematicChain& chain, const KinematicsData& data,
                    const Eigen::Vector3d& g_W, VectorJ* tau_g) {
  const int n = chain.num_joints();
  tau_g->setZero(n);
  // Joint i carries every link after it. Sweeping from the tip keeps their total mass and first
  // moment, so tau_i = -(J_i^T) sum m_k g collapses to one cross product per joint:
  // revolute  tau_i = -a_i . ((sum m_k p_Ck - M p_Ji) x g),   prismatic  tau_i = -a_i . (M g).
  double mass_kg = 0;
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();  // sum m_k p_WCk, kg m
  for (int i = n - 1; i >= 0; --i) {
    const Inertial& inertial = chain.links()[Index(i) + 1].inertial;
    mass_kg += inertial.mass_kg;
    first_moment += inertial.mass_kg * data.p_WC[Index(i) + 1];
    const Eigen::Vector3d& a = data.a_WJ[Index(i)];
    if (chain.joints()[Index(i)].type == JointType::kRevolute) {
      (*tau_g)(i) = -a.dot((first_moment - mass_kg * data.p_WJ[Index(i)]).cross(g_W));
    } else {
      (*tau_g)(i) = -a.dot(mass_kg * g_W);
    }
  }
}

void MassMatrix(const KinematicChain& chain, const KinematicsData& data, MatrixJ* M) {
  const int n = chain.num_joints();
  M->resize(n, n);
  // The composite-rigid-body algorithm (Featherstone, Rigid Body Dynamics Algorithms, Sec. 6.2)
  // in W, with moments taken about r0, joint 0's origin (near the arm, so nothing cancels when
  // the arm stands far from W's origin). Sweeping from the tip keeps the composite of the links
  // that joint j moves (j+1..n): its mass m, first moment h = sum m_k (p_Ck - r0) and rotational
  // inertia about r0, J = sum R I_C R^T + m_k (|p|^2 1 - p p^T). Joint i at unit rate is the twist
  // (w_i, v_i) about r0; the composite's momentum under joint j's twist is H = J w_j + h x v_j
  // (about r0), L = m v_j - h x w_j, and M_ij = w_i . H + v_i . L for i <= j: O(n^2), against
  // the O(n^3) of summing J_k^T M_k J_k over the links.
  const Eigen::Vector3d& r0 = data.p_WJ[0];
  std::array<Eigen::Vector3d, controller::kMaxJoints> w, v;
  for (int i = 0; i < n; ++i) {
    w[Index(i)] = AngularColumn(chain, data, i);
    v[Index(i)] = LinearColumn(chain, data, i, r0);
  }
  double m = 0;
  Eigen::Vector3d h = Eigen::Vector3d::Zero();
  Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
  for (int j = n - 1; j >= 0; --j) {
    const Inertial& inertial = chain.links()[Index(j) + 1].inertial;
    const Eigen::Matrix3d& R_WL = data.X_WL[Index(j) + 1].linear();
    const Eigen::Vector3d p = data.p_WC[Index(j) + 1] - r0;
    m += inertial.mass_kg;
    h += inertial.mass_kg * p;
    J.noalias() += R_WL * inertial.I_C_L * R_WL.transpose();
    J += inertial.mass_kg * (p.squaredNorm() * Eigen::Matrix3d::Identity() - p * p.transpose());
    const Eigen::Vector3d H = J * w[Index(j)] + h.cross(v[Index(j)]);
    const Eigen::Vector3d L = m * v[Index(j)] - h.cross(w[Index(j)]);
    for (int i = 0; i <= j; ++i) {
      (*M)(i, j) = w[Index(i)].dot(H) + v[Index(i)].dot(L);
      (*M)(j, i) = (*M)(i, j);
    }
  }
}

}  // namespace ajar::geometry
