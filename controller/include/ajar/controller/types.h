#pragma once
// ajar's conventions, said once for every layer:
// - SI units throughout: m, s, kg, N, N m, rad. A name carries its unit where it is not obvious
//   (force_limit_N, kappa_d_N_per_s).
// - Frames follow Drake's monogram notation: p_WE is the position of point E in frame W, X_WE the
//   pose of frame E in W, v_WE its translational velocity, f_WH a force at H expressed in W.
//   W is the world (z up, gravity -z), B a robot's base, L a link, E the end-effector (grasp point),
//   H a handle, M a mechanism's moving link.
// - A geometric Jacobian J_WE (6 x n) maps joint velocities to [v_WE; w_WE], translation first.
// - A wrench or force named f_*H is the one the robot applies to the environment (libfranka's sign).
//
// The control laws use fixed-capacity Eigen types so that a control cycle never allocates.
#include <Eigen/Core>

namespace ajar::controller {

/// Largest number of arm joints a controller handles (the LWR has 7).
inline constexpr int kMaxJoints = 7;

/// Joint-space vector (n x 1, n <= kMaxJoints), stored inline: never allocates.
using VectorJ = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxJoints, 1>;
/// Joint-space square matrix (n x n), stored inline.
using MatrixJ =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxJoints, kMaxJoints>;
/// Geometric Jacobian (6 x n): rows 0-2 translational, rows 3-5 rotational, both in W.
using Jacobian6 = Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::ColMajor, 6, kMaxJoints>;
/// Translational Jacobian (3 x n).
using Jacobian3 = Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::ColMajor, 3, kMaxJoints>;

/// Joint limits of an arm, each (n x 1). Unit: rad (m for prismatic joints).
struct JointLimits {
  VectorJ lower;
  VectorJ upper;
};

}  // namespace ajar::controller
