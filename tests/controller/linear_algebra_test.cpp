#include "ajar/controller/linear_algebra.h"

#include <gtest/gtest.h>

#include "test_util.h"

namespace ajar::controller {
namespace {

using test::NearEach;
using test::Vec;
using Vector6d = Eigen::Matrix<double, 6, 1>;

TEST(DampedPseudoInverseTest, SquareInvertibleIsTheInverse) {
  // J = diag(1, 2, 4), lambda = 0: J^# = J^-1, so J^# (1, 1, 1) = (1, 1/2, 1/4).
  Jacobian3 J = Jacobian3::Zero(3, 3);
  J.diagonal() << 1, 2, 4;
  const VectorJ u = DampedPseudoInverseTimes(J, Eigen::Vector3d(1, 1, 1), 0.0);
  EXPECT_TRUE(NearEach(u, Vec({1, 0.5, 0.25}), 1e-15));
}

TEST(DampedPseudoInverseTest, RedundantGivesMinimumNormSolution) {
  // J = [I_3 | e_1] (3 x 4): J J^T = diag(2, 1, 1). x = (2, 3, 4):
  // y = (J J^T)^-1 x = (1, 3, 4); J^T y = (1, 3, 4, 1). Check: J (1,3,4,1) = (1+1, 3, 4) = x,
  // and the redundant pair (joints 0 and 3) shares the x-motion equally (minimum norm).
  Jacobian3 J = Jacobian3::Zero(3, 4);
  J.leftCols<3>().setIdentity();
  J(0, 3) = 1;
  const VectorJ u = DampedPseudoInverseTimes(J, Eigen::Vector3d(2, 3, 4), 0.0);
  EXPECT_TRUE(NearEach(u, Vec({1, 3, 4, 1}), 1e-15));
}

TEST(DampedPseudoInverseTest, DampingShrinksTheSolution) {
  // J = diag(1, 2, 4), lambda = 1: per axis j / (j^2 + 1) = 1/2, 2/5, 4/17.
  Jacobian3 J = Jacobian3::Zero(3, 3);
  J.diagonal() << 1, 2, 4;
  const VectorJ u = DampedPseudoInverseTimes(J, Eigen::Vector3d(1, 1, 1), 1.0);
  EXPECT_TRUE(NearEach(u, Vec({0.5, 0.4, 4.0 / 17.0}), 1e-15));
}

TEST(DampedPseudoInverseTest, SixDimensionalRedundant) {
  // J = [I_6 | e_1] (6 x 7): J J^T = diag(2, 1, 1, 1, 1, 1). x = (2, 3, 4, 5, 6, 7):
  // y = (1, 3, 4, 5, 6, 7); J^T y = (1, 3, 4, 5, 6, 7, 1).
  Jacobian6 J = Jacobian6::Zero(6, 7);
  J.leftCols<6>().setIdentity();
  J(0, 6) = 1;
  Vector6d x;
  x << 2, 3, 4, 5, 6, 7;
  const VectorJ u = DampedPseudoInverseTimes(J, x, 0.0);
  EXPECT_TRUE(NearEach(u, Vec({1, 3, 4, 5, 6, 7, 1}), 1e-15));
  EXPECT_TRUE(NearEach(J * u, x, 1e-15));
}

TEST(DampedPseudoInverseTest, SixDimensionalDamped) {
  // J = I_6, lambda = 1: J^T (I + I)^-1 x = x / 2.
  const Jacobian6 J = Jacobian6::Identity(6, 6);
  Vector6d x;
  x << 2, 4, 6, 8, 10, 12;
  const VectorJ u = DampedPseudoInverseTimes(J, x, 1.0);
  EXPECT_TRUE(NearEach(u, Vec({1, 2, 3, 4, 5, 6}), 1e-15));
}

TEST(DampedPseudoInverseTest, OneFactorisationServesSeveralVectors) {
  // J = [I_6 | e_1], lambda = 0 as above: J^# e_1 = (1/2, 0, 0, 0, 0, 0, 1/2) and J^# e_4 = e_4;
  // each is bit for bit the one-shot function's.
  Jacobian6 J = Jacobian6::Zero(6, 7);
  J.leftCols<6>().setIdentity();
  J(0, 6) = 1;
  const DampedPseudoInverse6 J_pinv(J, 0.0);
  const Vector6d e1 = Vector6d::Unit(0), e4 = Vector6d::Unit(3);
  EXPECT_TRUE(NearEach(J_pinv.Times(e1), Vec({0.5, 0, 0, 0, 0, 0, 0.5}), 1e-15));
  EXPECT_TRUE(NearEach(J_pinv.Times(e4), Vec({0, 0, 0, 1, 0, 0, 0}), 1e-15));
  Jacobian6 K(6, 7);
  K << 0.3, -0.2, 0.5, 0.1, 0.9, -0.4, 0.2, 0.7, 0.1, -0.3, 0.8, 0.2, 0.5, -0.6, 0.2, 0.4, 0.6,
      -0.1, 0.3, 0.9, 0.1, -0.5, 0.3, 0.2, 0.7, -0.8, 0.1, 0.4, 0.1, 0.6, -0.7, 0.3, 0.5, 0.2,
      0.8, 0.9, -0.2, 0.4, 0.6, -0.3, 0.1, 0.5;
  const DampedPseudoInverse6 K_pinv(K, 0.05);
  for (const Vector6d& x : {e1, e4, Vector6d(Vector6d::Constant(0.3))}) {
    const VectorJ once = K_pinv.Times(x), alone = DampedPseudoInverseTimes(K, x, 0.05);
    for (int i = 0; i < 7; ++i) EXPECT_EQ(once[i], alone[i]);
  }
}

TEST(DampedPseudoInverseTest, SingularUndampedStaysFinite) {
  // J = diag(1, 0, 2) (3 x 3) is singular; with lambda = 0 the zero pivot is dropped as in the
  // Moore-Penrose pseudo-inverse: J^+ (1, 1, 1) = (1, 0, 1/2).
  Jacobian3 J = Jacobian3::Zero(3, 3);
  J.diagonal() << 1, 0, 2;
  const VectorJ u = DampedPseudoInverseTimes(J, Eigen::Vector3d(1, 1, 1), 0.0);
  EXPECT_TRUE(NearEach(u, Vec({1, 0, 0.5}), 1e-15));
}

TEST(StaticForceTest, SquareJacobianRecoversTheForce) {
  // J_p = diag(1, 2, 4), f = (3, -1, 0.5): tau = J_p^T f = (3, -2, 2).
  // (J_p J_p^T)^-1 J_p tau = diag(1, 4, 16)^-1 (3, -4, 8) = (3, -1, 0.5).
  Jacobian3 J_p = Jacobian3::Zero(3, 3);
  J_p.diagonal() << 1, 2, 4;
  const Eigen::Vector3d f = StaticForceFromTorque(J_p, Vec({3, -2, 2}), 0.0);
  EXPECT_TRUE(NearEach(f, Eigen::Vector3d(3, -1, 0.5), 1e-15));
}

TEST(StaticForceTest, IgnoresTorqueThatNoHandForceBalances) {
  // J_p = [I_3 | e_1] (3 x 4); null(J_p) = span(1, 0, 0, -1). f = (1, 2, 3) gives
  // J_p^T f = (1, 2, 3, 1); add 5 (1, 0, 0, -1): tau = (6, 2, 3, -4).
  // J_p tau = (6 - 4, 2, 3) = (2, 2, 3); (J_p J_p^T)^-1 = diag(1/2, 1, 1) -> f = (1, 2, 3).
  Jacobian3 J_p = Jacobian3::Zero(3, 4);
  J_p.leftCols<3>().setIdentity();
  J_p(0, 3) = 1;
  const Eigen::Vector3d f = StaticForceFromTorque(J_p, Vec({6, 2, 3, -4}), 0.0);
  EXPECT_TRUE(NearEach(f, Eigen::Vector3d(1, 2, 3), 1e-15));
}

TEST(StaticForceTest, Damped) {
  // J_p = I_3, lambda = 1: (I + I)^-1 tau = tau / 2.
  const Jacobian3 J_p = Jacobian3::Identity(3, 3);
  const Eigen::Vector3d f = StaticForceFromTorque(J_p, Vec({2, -4, 6}), 1.0);
  EXPECT_TRUE(NearEach(f, Eigen::Vector3d(1, -2, 3), 1e-15));
}

}  // namespace
}  // namespace ajar::controller
