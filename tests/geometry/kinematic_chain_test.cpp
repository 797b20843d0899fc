// Kinematics of a serial chain: hand-worked values on a planar two-link arm, and on the LWR model
// checks against finite differences of forward kinematics and energies computed independently.
#include "ajar/geometry/kinematic_chain.h"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "allocation_counter.h"

#include <atomic>
#include <cmath>
#include <cstddef>
#include <random>
#include <string>
#include <vector>

namespace ajar::geometry {
namespace {

using test_support::AllocationCounter;

const std::string kLwrPath = std::string(AJAR_SOURCE_DIR) + "/worlds/robots/lwr4.urdf";

// Two unit-length links turning about z, each of mass 1 kg with its COM at mid-length and an
// inertia of 0.1 kg m^2 about z; the end effector E sits at the tip of link 2 through a fixed
// joint. In the x-y plane with gravity along -y this is the textbook planar arm.
constexpr char kPlanarArm[] = R"(<robot name="planar">
  <link name="base"/>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="l1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="10" velocity="1"/>
  </joint>
  <link name="l1">
    <inertial><origin xyz="0.5 0 0"/><mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.1"/></inertial>
  </link>
  <joint name="j2" type="revolute">
    <parent link="l1"/><child link="l2"/>
    <origin xyz="1 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="10" velocity="1"/>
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

VectorJ Q(std::initializer_list<double> values) {
  VectorJ q(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double v : values) q(i++) = v;
  return q;
}

KinematicChain PlanarArm() {
  return KinematicChain::FromUrdfString(kPlanarArm, "base", "tip", "planar.urdf");
}

KinematicChain Lwr() { return KinematicChain::FromUrdfFile(kLwrPath, "lwr_base", "lwr_ee"); }

// Uniform configurations inside the joint limits, from a fixed seed.
VectorJ RandomConfiguration(const KinematicChain& chain, std::mt19937* rng, double shrink = 0.9) {
  VectorJ q(chain.num_joints());
  for (int i = 0; i < chain.num_joints(); ++i) {
    const ChainJoint& joint = chain.joints()[static_cast<std::size_t>(i)];
    std::uniform_real_distribution<double> u(shrink * joint.lower, shrink * joint.upper);
    q(i) = u(*rng);
  }
  return q;
}

// Angular velocity w (in W) that turns R_minus into R_plus over 2 h: R_plus R_minus^T = exp(2h w).
Eigen::Vector3d AngularVelocity(const Eigen::Matrix3d& R_plus, const Eigen::Matrix3d& R_minus,
                                double h) {
  const Eigen::AngleAxisd delta(R_plus * R_minus.transpose());
  return delta.angle() * delta.axis() / (2 * h);
}

TEST(PlanarChainTest, ForwardKinematicsMatchesHandComputedPose) {
  const KinematicChain chain = PlanarArm();
  ASSERT_EQ(chain.num_joints(), 2);
  KinematicsData data(chain);
  // q = (0, pi/2): link 1 along x, link 2 along y, so E = (1, 1, 0) with E's x axis along W's y.
  ForwardKinematics(chain, Eigen::Isometry3d::Identity(), Q({0, M_PI / 2}), &data);
  EXPECT_TRUE(data.X_WE.translation().isApprox(Eigen::Vector3d(1, 1, 0), 1e-12))
      << data.X_WE.translation().transpose();
  EXPECT_TRUE(data.X_WE.linear().col(0).isApprox(Eigen::Vector3d(0, 1, 0), 1e-12));
  EXPECT_TRUE(data.p_WJ[1].isApprox(Eigen::Vector3d(1, 0, 0), 1e-12));
  EXPECT_TRUE(data.a_WJ[1].isApprox(Eigen::Vector3d(0, 0, 1), 1e-12));
  // COMs at mid-length: (0.5, 0, 0) and (1, 0.5, 0).
  EXPECT_TRUE(data.p_WC[1].isApprox(Eigen::Vector3d(0.5, 0, 0), 1e-12));
  EXPECT_TRUE(data.p_WC[2].isApprox(Eigen::Vector3d(1, 0.5, 0), 1e-12));

  // A general configuration: p_E = (c1 + c12, s1 + s12, 0).
  const double q1 = 0.3, q2 = -0.7;
  ForwardKinematics(chain, Eigen::Isometry3d::Identity(), Q({q1, q2}), &data);
  const Eigen::Vector3d expected(std::cos(q1) + std::cos(q1 + q2),
                                 std::sin(q1) + std::sin(q1 + q2), 0);
  EXPECT_NEAR((data.X_WE.translation() - expected).norm(), 0, 1e-12);
}

TEST(PlanarChainTest, BasePoseIsAppliedFirst) {
  const KinematicChain chain = PlanarArm();
  KinematicsData data(chain);
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.translate(Eigen::Vector3d(2, -1, 0.5));
  X_WB.rotate(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  ForwardKinematics(chain, X_WB, Q({0, 0}), &data);
  // Arm straight along B's x axis, which is W's y axis: E = (2, -1, 0.5) + (0, 2, 0).
  EXPECT_TRUE(data.X_WE.translation().isApprox(Eigen::Vector3d(2, 1, 0.5), 1e-12))
      << data.X_WE.translation().transpose();
  EXPECT_TRUE(data.X_WL[0].isApprox(X_WB, 1e-15));
}

TEST(PlanarChainTest, JacobianMatchesHandComputedColumns) {
  const KinematicChain chain = PlanarArm();
  KinematicsData data(chain);
  Jacobian6 J;
  // At q = (0, pi/2): E = (1, 1, 0). Column 1 = z x (E - 0) = (-1, 1, 0); column 2 =
  // z x (E - (1, 0, 0)) = (-1, 0, 0); both angular parts are z.
  ForwardKinematics(chain, Eigen::Isometry3d::Identity(), Q({0, M_PI / 2}), &data);
  EndEffectorJacobian(chain, data, &J);
  ASSERT_EQ(J.cols(), 2);
  Jacobian6 expected(6, 2);
  expected << -1, -1,  //
      1, 0,            //
      0, 0,            //
      0, 0,            //
      0, 0,            //
      1, 1;
  EXPECT_TRUE(J.isApprox(expected, 1e-12)) << J;

  // The COM of link 1 moves with joint 1 only: column 1 = z x (0.5, 0, 0) = (0, 0.5, 0).
  PointJacobian(chain, data, 1, data.p_WC[1], &J);
  expected << 0, 0,  //
      0.5, 0,        //
      0, 0,          //
      0, 0,          //
      0, 0,          //
      1, 0;
  EXPECT_TRUE(J.isApprox(expected, 1e-12)) << J;
}

TEST(PlanarChainTest, GravityTorquesMatchHandComputedValues) {
  const KinematicChain chain = PlanarArm();
  KinematicsData data(chain);
  VectorJ tau;
  const double g = 9.81;
  const Eigen::Vector3d g_W(0, -g, 0);  // the arm's plane is vertical: y up
  // Potential V = m g (0.5 s1) + m g (s1 + 0.5 s12), so the holding torques are
  // tau1 = dV/dq1 = g (0.5 c1 + c1 + 0.5 c12), tau2 = dV/dq2 = 0.5 g c12.
  const double q1 = 0.4, q2 = 0.9;
  ForwardKinematics(chain, Eigen::Isometry3d::Identity(), Q({q1, q2}), &data);
  GravityTorques(chain, data, g_W, &tau);
  ASSERT_EQ(tau.size(), 2);
  EXPECT_NEAR(tau(0), g * (1.5 * std::cos(q1) + 0.5 * std::cos(q1 + q2)), 1e-12);
  EXPECT_NEAR(tau(1), g * 0.5 * std::cos(q1 + q2), 1e-12);

  // Stretched out horizontally: tau1 = g (0.5 + 1.5) = 2 g, tau2 = 0.5 g.
  ForwardKinematics(chain, Eigen::Isometry3d::Identity(), Q({0, 0}), &data);
  GravityTorques(chain, data, g_W, &tau);
  EXPECT_NEAR(tau(0), 2 * g, 1e-12);
  EXPECT_NEAR(tau(1), 0.5 * g, 1e-12);
}

TEST(PlanarChainTest, MassMatrixMatchesHandComputedValues) {
  const KinematicChain chain = PlanarArm();
  KinematicsData data(chain);
  MatrixJ M;
  // With m = 1, l1 = 1, lc = 0.5, I = 0.1 (the textbook two-link arm):
  //   M11 = m lc^2 + I + m (l1^2 + lc^2 + 2 l1 lc c2) + I = 1.5 + c2 + 0.2
  //   M12 = m (lc^2 + l1 lc c2) + I                        = 0.25 + 0.5 c2 + 0.1
  //   M22 = m lc^2 + I                                      = 0.35
  const double q2 = 0.8;
  ForwardKinematics(chain, Eigen::Isometry3d::Identity(), Q({-1.1, q2}), &data);
  MassMatrix(chain, data, &M);
  ASSERT_EQ(M.rows(), 2);
  ASSERT_EQ(M.cols(), 2);
  const double c2 = std::cos(q2);
  EXPECT_NEAR(M(0, 0), 1.7 + c2, 1e-12);
  EXPECT_NEAR(M(0, 1), 0.35 + 0.5 * c2, 1e-12);
  EXPECT_NEAR(M(1, 0), 0.35 + 0.5 * c2, 1e-12);
  EXPECT_NEAR(M(1, 1), 0.35, 1e-12);
}

// One prismatic joint along x carrying 2 kg, then a revolute joint about z: checks the prismatic
// columns [a; 0] and that a prismatic joint holds the weight of everything after it.
constexpr char kSliderArm[] = R"(<robot name="slider">
  <link name="base"/>
  <joint name="slide" type="prismatic">
    <parent link="base"/><child link="carriage"/>
    <origin xyz="0 0 1" rpy="0 0 0"/><axis xyz="2 0 0"/>
    <limit lower="-0.5" upper="0.5" effort="100" velocity="1"/>
  </joint>
  <link name="carriage">
    <inertial><origin xyz="0 0 0"/><mass value="2"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
  </link>
  <joint name="turn" type="revolute">
    <parent link="carriage"/><child link="arm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="10" velocity="1"/>
  </joint>
  <link name="arm">
    <inertial><origin xyz="0.5 0 0"/><mass value="1"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
  </link>
</robot>)";

TEST(SliderChainTest, PrismaticJointKinematicsAndGravity) {
  const KinematicChain chain =
      KinematicChain::FromUrdfString(kSliderArm, "base", "arm", "slider.urdf");
  ASSERT_EQ(chain.num_joints(), 2);
  EXPECT_EQ(chain.joints()[0].type, JointType::kPrismatic);
  EXPECT_TRUE(chain.joints()[0].axis_J.isApprox(Eigen::Vector3d::UnitX()));  // normalised
  KinematicsData data(chain);
  ForwardKinematics(chain, Eigen::Isometry3d::Identity(), Q({0.3, 0}), &data);
  // The carriage slides to x = 0.3 at height 1; E is the arm's frame origin (X_LE = identity).
  EXPECT_TRUE(data.X_WE.translation().isApprox(Eigen::Vector3d(0.3, 0, 1), 1e-12));
  Jacobian6 J;
  PointJacobian(chain, data, 2, data.p_WC[2], &J);
  // Arm COM at (0.8, 0, 1): slide column (1,0,0 | 0,0,0); turn column y x (0.5,0,0) = (0,0,-0.5).
  Jacobian6 expected(6, 2);
  expected << 1, 0,  //
      0, 0,          //
      0, -0.5,       //
      0, 0,          //
      0, 1,          //
      0, 0;
  EXPECT_TRUE(J.isApprox(expected, 1e-12)) << J;
  VectorJ tau;
  // Gravity along -x pulls the 3 kg against the slide: hold with +3 g. The turn joint holds the
  // arm's 1 kg at lever arm 0 about y (gravity along the arm): 0.
  GravityTorques(chain, data, Eigen::Vector3d(-9.81, 0, 0), &tau);
  EXPECT_NEAR(tau(0), 3 * 9.81, 1e-12);
  EXPECT_NEAR(tau(1), 0, 1e-12);
  // Gravity along -z: the slide holds nothing. The arm's COM height is 1 - 0.5 sin(q2) (turning
  // about +y takes x towards -z), so V = m g (1 - 0.5 sin q2) and tau2 = dV/dq2 = -0.5 g at q2 = 0.
  GravityTorques(chain, data, Eigen::Vector3d(0, 0, -9.81), &tau);
  EXPECT_NEAR(tau(0), 0, 1e-12);
  EXPECT_NEAR(tau(1), -0.5 * 9.81, 1e-12);
  // Mass matrix: M11 = 2 + 1 (both move with the slide), M12 = m v_slide . v_turn = 1 * (1,0,0) .
  // (0,0,-0.5) = 0, M22 = m 0.5^2 = 0.25 (the arm is a point mass).
  MatrixJ M;
  MassMatrix(chain, data, &M);
  EXPECT_NEAR(M(0, 0), 3, 1e-12);
  EXPECT_NEAR(M(0, 1), 0, 1e-12);
  EXPECT_NEAR(M(1, 1), 0.25, 1e-12);
}

TEST(LwrKinematicsTest, ZeroConfigurationPointsStraightUp) {
  const KinematicChain chain = Lwr();
  ASSERT_EQ(chain.num_joints(), 7);
  KinematicsData data(chain);
  ForwardKinematics(chain, Eigen::Isometry3d::Identity(), VectorJ::Zero(7), &data);
  // 0.3105 m base to J2, 0.4 m J2 to J4, 0.39 m J4 to J6, 0.078 m to the flange, 0.05 m hook.
  const double height = 0.3105 + 0.4 + 0.39 + 0.078 + 0.05;
  EXPECT_NEAR((data.X_WE.translation() - Eigen::Vector3d(0, 0, height)).norm(), 0, 1e-12)
      << data.X_WE.translation().transpose();
  EXPECT_TRUE(data.X_WE.linear().isApprox(Eigen::Matrix3d::Identity(), 1e-12));
  // Joint axes alternate z, y, z, y, z, y, z.
  for (int i = 0; i < 7; ++i) {
    const Eigen::Vector3d expected = i % 2 == 0 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitY();
    EXPECT_TRUE(data.a_WJ[static_cast<std::size_t>(i)].isApprox(expected, 1e-12)) << "joint " << i;
  }
  EXPECT_NEAR(data.p_WJ[1].z(), 0.3105, 1e-12);
  EXPECT_NEAR(data.p_WJ[3].z(), 0.7105, 1e-12);
  EXPECT_NEAR(data.p_WJ[5].z(), 1.1005, 1e-12);
}

TEST(LwrKinematicsTest, JacobianMatchesFiniteDifferences) {
  const KinematicChain chain = Lwr();
  const int n = chain.num_joints();
  KinematicsData data(chain), plus(chain), minus(chain);
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.translate(Eigen::Vector3d(0.3, -0.2, 0.7));
  X_WB.rotate(Eigen::AngleAxisd(0.6, Eigen::Vector3d(1, 2, 3).normalized()));
  std::mt19937 rng(7);
  const double h = 1e-6;
  for (int trial = 0; trial < 10; ++trial) {
    const VectorJ q = RandomConfiguration(chain, &rng);
    ForwardKinematics(chain, X_WB, q, &data);
    Jacobian6 J, J_P;
    EndEffectorJacobian(chain, data, &J);
    // A point fixed to link 4, 0.1 m off its axis.
    const int link = 4;
    const Eigen::Vector3d p_LP(0.1, 0.02, 0.05);
    PointJacobian(chain, data, link, data.X_WL[link] * p_LP, &J_P);
    for (int j = 0; j < n; ++j) {
      VectorJ dq = VectorJ::Zero(n);
      dq(j) = h;
      ForwardKinematics(chain, X_WB, q + dq, &plus);
      ForwardKinematics(chain, X_WB, q - dq, &minus);
      const Eigen::Vector3d v =
          (plus.X_WE.translation() - minus.X_WE.translation()) / (2 * h);
      const Eigen::Vector3d w = AngularVelocity(plus.X_WE.linear(), minus.X_WE.linear(), h);
      EXPECT_NEAR((J.col(j).head<3>() - v).norm(), 0, 1e-8) << "trial " << trial << " col " << j;
      EXPECT_NEAR((J.col(j).tail<3>() - w).norm(), 0, 1e-8) << "trial " << trial << " col " << j;
      const Eigen::Vector3d v_P = (plus.X_WL[link] * p_LP - minus.X_WL[link] * p_LP) / (2 * h);
      const Eigen::Vector3d w_P =
          AngularVelocity(plus.X_WL[link].linear(), minus.X_WL[link].linear(), h);
      EXPECT_NEAR((J_P.col(j).head<3>() - v_P).norm(), 0, 1e-8) << "trial " << trial << " " << j;
      EXPECT_NEAR((J_P.col(j).tail<3>() - w_P).norm(), 0, 1e-8) << "trial " << trial << " " << j;
    }
  }
}

// Potential energy of the whole arm in gravity g_W: V = -sum m_k g_W . p_WCk.
double PotentialEnergy(const KinematicChain& chain, const KinematicsData& data,
                       const Eigen::Vector3d& g_W) {
  double V = 0;
  for (std::size_t k = 0; k < chain.links().size(); ++k) {
    V -= chain.links()[k].inertial.mass_kg * g_W.dot(data.p_WC[k]);
  }
  return V;
}

TEST(LwrKinematicsTest, GravityTorquesAreTheGradientOfPotentialEnergy) {
  const KinematicChain chain = Lwr();
  const int n = chain.num_joints();
  KinematicsData data(chain), plus(chain), minus(chain);
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.rotate(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()));  // a tilted mount
  const Eigen::Vector3d g_W(0, 0, -9.81);
  std::mt19937 rng(11);
  const double h = 1e-6;
  for (int trial = 0; trial < 10; ++trial) {
    const VectorJ q = RandomConfiguration(chain, &rng);
    ForwardKinematics(chain, X_WB, q, &data);
    VectorJ tau;
    GravityTorques(chain, data, g_W, &tau);
    ASSERT_EQ(tau.size(), n);
    for (int j = 0; j < n; ++j) {
      VectorJ dq = VectorJ::Zero(n);
      dq(j) = h;
      ForwardKinematics(chain, X_WB, q + dq, &plus);
      ForwardKinematics(chain, X_WB, q - dq, &minus);
      const double dV =
          (PotentialEnergy(chain, plus, g_W) - PotentialEnergy(chain, minus, g_W)) / (2 * h);
      EXPECT_NEAR(tau(j), dV, 1e-6) << "trial " << trial << " joint " << j;
    }
  }
  // Straight up, gravity along the arm: nothing to hold.
  ForwardKinematics(chain, Eigen::Isometry3d::Identity(), VectorJ::Zero(n), &data);
  VectorJ tau;
  GravityTorques(chain, data, g_W, &tau);
  EXPECT_NEAR(tau.norm(), 0, 1e-12);
}

// Kinetic energy at (q, qd), from link velocities found by finite differences of FK alone:
// T = sum_k 0.5 m_k |v_Ck|^2 + 0.5 w_k^T (R I_C_L R^T) w_k.
double KineticEnergy(const KinematicChain& chain, const VectorJ& q, const VectorJ& qd) {
  const double h = 1e-6;
  KinematicsData at(chain), plus(chain), minus(chain);
  ForwardKinematics(chain, Eigen::Isometry3d::Identity(), q, &at);
  ForwardKinematics(chain, Eigen::Isometry3d::Identity(), q + h * qd, &plus);
  ForwardKinematics(chain, Eigen::Isometry3d::Identity(), q - h * qd, &minus);
  double T = 0;
  for (std::size_t k = 1; k < chain.links().size(); ++k) {
    const Inertial& inertial = chain.links()[k].inertial;
    const Eigen::Vector3d v = (plus.p_WC[k] - minus.p_WC[k]) / (2 * h);
    const Eigen::Vector3d w = AngularVelocity(plus.X_WL[k].linear(), minus.X_WL[k].linear(), h);
    const Eigen::Matrix3d R = at.X_WL[k].linear();
    T += 0.5 * inertial.mass_kg * v.squaredNorm() +
         0.5 * w.dot(R * inertial.I_C_L * R.transpose() * w);
  }
  return T;
}

TEST(LwrKinematicsTest, MassMatrixMatchesKineticEnergy) {
  const KinematicChain chain = Lwr();
  const int n = chain.num_joints();
  KinematicsData data(chain);
  std::mt19937 rng(3);
  for (int trial = 0; trial < 5; ++trial) {
    const VectorJ q = RandomConfiguration(chain, &rng);
    ForwardKinematics(chain, Eigen::Isometry3d::Identity(), q, &data);
    MatrixJ M;
    MassMatrix(chain, data, &M);
    ASSERT_EQ(M.rows(), n);
    // Every entry by polarisation: T(e_i) = M_ii / 2, T(e_i + e_j) = (M_ii + 2 M_ij + M_jj) / 2.
    for (int i = 0; i < n; ++i) {
      const VectorJ e_i = VectorJ::Unit(n, i);
      const double T_i = KineticEnergy(chain, q, e_i);
      EXPECT_NEAR(M(i, i), 2 * T_i, 1e-6) << "trial " << trial << " (" << i << "," << i << ")";
      for (int j = 0; j < i; ++j) {
        const VectorJ e_j = VectorJ::Unit(n, j);
        const double T_ij = KineticEnergy(chain, q, e_i + e_j);
        const double T_j = KineticEnergy(chain, q, e_j);
        EXPECT_NEAR(M(i, j), T_ij - T_i - T_j, 1e-6)
            << "trial " << trial << " (" << i << "," << j << ")";
      }
    }
    // And a generic velocity, as one number.
    VectorJ qd(n);
    std::normal_distribution<double> normal(0, 1);
    for (int i = 0; i < n; ++i) qd(i) = normal(rng);
    EXPECT_NEAR(0.5 * qd.dot(M * qd), KineticEnergy(chain, q, qd), 1e-6);
  }
}

TEST(LwrKinematicsTest, MassMatrixIsSymmetricPositiveDefinite) {
  const KinematicChain chain = Lwr();
  KinematicsData data(chain);
  std::mt19937 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    ForwardKinematics(chain, Eigen::Isometry3d::Identity(), RandomConfiguration(chain, &rng, 1.0),
                      &data);
    MatrixJ M;
    MassMatrix(chain, data, &M);
    EXPECT_EQ((M - M.transpose()).norm(), 0) << "trial " << trial;
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen{Eigen::MatrixXd(M)};
    EXPECT_GT(eigen.eigenvalues().minCoeff(), 1e-6) << "trial " << trial;
  }
}

// M(q) is the arm's own: where its base stands, and how it is turned, changes nothing (here a
// base 100 m from W's origin, where moments about that origin would cancel to 1e-12).
TEST(LwrKinematicsTest, MassMatrixDoesNotDependOnTheBasePose) {
  const KinematicChain chain = Lwr();
  KinematicsData data(chain);
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.translate(Eigen::Vector3d(100, -50, 3));
  X_WB.rotate(Eigen::AngleAxisd(2.0, Eigen::Vector3d(1, 2, 3).normalized()));
  std::mt19937 rng(11);
  for (int trial = 0; trial < 5; ++trial) {
    const VectorJ q = RandomConfiguration(chain, &rng);
    MatrixJ M_here, M_there;
    ForwardKinematics(chain, Eigen::Isometry3d::Identity(), q, &data);
    MassMatrix(chain, data, &M_here);
    ForwardKinematics(chain, X_WB, q, &data);
    MassMatrix(chain, data, &M_there);
    EXPECT_LT((M_there - M_here).norm(), 1e-12 * M_here.norm()) << "trial " << trial;
  }
}

TEST(LwrKinematicsTest, EvaluationsAllocateNothing) {
  const KinematicChain chain = Lwr();
  KinematicsData data(chain);  // allocates, once
  const VectorJ q = VectorJ::Constant(7, 0.3);
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.translate(Eigen::Vector3d(0.1, 0.2, 0.3));
  Jacobian6 J, J_P;
  VectorJ tau;
  MatrixJ M;
  AllocationCounter counter;
  ForwardKinematics(chain, X_WB, q, &data);
  EndEffectorJacobian(chain, data, &J);
  PointJacobian(chain, data, 3, data.p_WC[3], &J_P);
  GravityTorques(chain, data, Eigen::Vector3d(0, 0, -9.81), &tau);
  MassMatrix(chain, data, &M);
  const long allocations = counter.Stop();
  EXPECT_EQ(allocations, 0);
  // The results are real ones, not skipped work.
  EXPECT_EQ(J.cols(), 7);
  EXPECT_GT(tau.norm(), 1);
  EXPECT_GT(M.trace(), 0);
}

TEST(LwrKinematicsTest, LimitsComeFromTheModel) {
  const KinematicChain chain = Lwr();
  const JointLimits limits = chain.limits();
  const VectorJ effort = chain.effort_limits();
  const VectorJ velocity = chain.velocity_limits();
  const double big = 2.9670597, small = 2.0943951;  // 170 and 120 degrees
  const double expected_upper[7] = {big, small, big, small, big, small, big};
  const double expected_effort[7] = {176, 176, 100, 100, 100, 38, 38};
  ASSERT_EQ(limits.lower.size(), 7);
  for (int i = 0; i < 7; ++i) {
    EXPECT_DOUBLE_EQ(limits.upper(i), expected_upper[i]) << i;
    EXPECT_DOUBLE_EQ(limits.lower(i), -expected_upper[i]) << i;
    EXPECT_DOUBLE_EQ(effort(i), expected_effort[i]) << i;
    EXPECT_DOUBLE_EQ(velocity(i), i < 4 ? 1.9 : 2.2) << i;
  }
}

}  // namespace
}  // namespace ajar::geometry
