#include "ajar/controller/admittance.h"

#include <gtest/gtest.h>

#include "config_problem.h"

#include <cmath>
#include <stdexcept>

#include "allocation_counter.h"
#include "test_util.h"

namespace ajar::controller {
namespace {

using test_support::kValid;
using test_support::Problem;

using test::NearEach;

// M_p = 2 kg, D_p = 10 N s/m, K_p = 100 N/m; M_r = 0.25 kg m^2, D_r = 1 N m s/rad.
constexpr AdmittanceParams kParams{.mass_kg = 2,
                                   .damping_Ns_per_m = 10,
                                   .stiffness_N_per_m = 100,
                                   .rot_inertia_kgm2 = 0.25,
                                   .rot_damping_Nms_per_rad = 1};

Eigen::Isometry3d At(const Eigen::Vector3d& p_WC) {
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.translation() = p_WC;
  return X_WC;
}

TEST(AdmittanceTest, TwoStepsFromRestByHand) {
  CartesianAdmittance admittance(kParams);
  const Eigen::Vector3d p0(1, 2, 3);
  admittance.Reset(At(p0));
  // The robot pushes the environment with f_WH = (-4, 0, 2), so the environment pushes C with
  // f_ext = (4, 0, -2); p_d is 0.1 m ahead in x, the spring adds -K (p - p_d) = (10, 0, 0).
  const Eigen::Vector3d f_WH(-4, 0, 2);
  const Eigen::Vector3d m_WH(0, 0, -0.5);  // m_ext = +0.5 N m about z
  const Eigen::Vector3d p_d = p0 + Eigen::Vector3d(0.1, 0, 0);
  const double h = 0.01;

  // Step 1: a = (14, 0, -2) / 2 = (7, 0, -1); v = h a = (0.07, 0, -0.01); p = p0 + h v (the new
  // velocity: explicit Euler would not move p yet) = (1.0007, 2, 2.9999).
  // Rotation: w_dot = 0.5 / 0.25 = 2 rad/s^2; w = 0.02 rad/s about z; turned by w h = 2e-4 rad.
  admittance.Update(f_WH, m_WH, p_d, h);
  EXPECT_TRUE(NearEach(admittance.v_WC(), Eigen::Vector3d(0.07, 0, -0.01), 1e-15));
  EXPECT_TRUE(NearEach(admittance.X_WC().translation(), Eigen::Vector3d(1.0007, 2, 2.9999), 1e-15));
  EXPECT_TRUE(NearEach(admittance.w_WC(), Eigen::Vector3d(0, 0, 0.02), 1e-15));
  EXPECT_TRUE(NearEach(admittance.X_WC().linear(),
                       Eigen::AngleAxisd(2e-4, Eigen::Vector3d::UnitZ()).toRotationMatrix(),
                       1e-15));

  // Step 2: p - p_d = (-0.0993, 0, -1e-4); f_ext - D v - K (p - p_d)
  // = (4 - 0.7 + 9.93, 0, -2 + 0.1 + 0.01) = (13.23, 0, -1.89); a = (6.615, 0, -0.945);
  // v = (0.13615, 0, -0.01945); p = (1.0007 + 0.0013615, 2, 2.9999 - 0.0001945).
  // Rotation: w_dot = (0.5 - 1 * 0.02) / 0.25 = 1.92; w = 0.0392; turned by a further 3.92e-4.
  admittance.Update(f_WH, m_WH, p_d, h);
  EXPECT_TRUE(NearEach(admittance.v_WC(), Eigen::Vector3d(0.13615, 0, -0.01945), 1e-15));
  EXPECT_TRUE(
      NearEach(admittance.X_WC().translation(), Eigen::Vector3d(1.0020615, 2, 2.9997055), 1e-15));
  EXPECT_TRUE(NearEach(admittance.w_WC(), Eigen::Vector3d(0, 0, 0.0392), 1e-15));
  EXPECT_TRUE(NearEach(admittance.X_WC().linear(),
                       Eigen::AngleAxisd(5.92e-4, Eigen::Vector3d::UnitZ()).toRotationMatrix(),
                       1e-15));
}

TEST(AdmittanceTest, StaticEquilibriumIsTheSpringLaw) {
  CartesianAdmittance admittance(kParams);
  admittance.Reset(At(Eigen::Vector3d(1, 2, 3)));
  const Eigen::Vector3d f_WH(3, -6, 9);
  const Eigen::Vector3d p_d(1, 2, 3);
  // zeta = D / (2 sqrt(M K)) = 0.35, decay rate D / (2 M) = 2.5 1/s: after 20 s the transient is
  // e^-50 of the start. At rest f_WH = K (p_d - p_C): p_C = p_d - f / K = (0.97, 2.06, 2.91).
  for (int step = 0; step < 20000; ++step) {
    admittance.Update(f_WH, Eigen::Vector3d::Zero(), p_d, 0.001);
  }
  const Eigen::Vector3d p_C = admittance.X_WC().translation();
  EXPECT_TRUE(NearEach(kParams.stiffness_N_per_m * (p_d - p_C), f_WH, 1e-9));
  EXPECT_TRUE(NearEach(p_C, Eigen::Vector3d(0.97, 2.06, 2.91), 1e-11));
  EXPECT_TRUE(NearEach(admittance.v_WC(), Eigen::Vector3d::Zero(), 1e-12));
  // No moment, no turn.
  EXPECT_TRUE(NearEach(admittance.X_WC().linear(), Eigen::Matrix3d::Identity(), 0));
}

// From rest 0.1 m short of p_d, no force, x = p - p_d; critically damped it is
// x(t) = x0 (1 + w t) e^-wt.
double CriticalResponseMaxError(double damping_Ns_per_m, double* largest_x) {
  AdmittanceParams params = kParams;
  params.mass_kg = 1;
  params.stiffness_N_per_m = 100;  // w = 10 rad/s
  params.damping_Ns_per_m = damping_Ns_per_m;
  CartesianAdmittance admittance(params);
  admittance.Reset(At(Eigen::Vector3d::Zero()));
  const Eigen::Vector3d p_d(0.1, 0, 0);
  const double h = 1e-3;
  const double x0 = -0.1;
  double max_error = 0;
  *largest_x = x0;
  for (int step = 1; step <= 3000; ++step) {
    admittance.Update(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), p_d, h);
    const double t = step * h;
    const double x = admittance.X_WC().translation().x() - p_d.x();
    max_error = std::max(max_error, std::abs(x - x0 * (1 + 10 * t) * std::exp(-10 * t)));
    *largest_x = std::max(*largest_x, x);
  }
  return max_error;
}

TEST(AdmittanceTest, CriticalDampingApproachesWithoutOvershoot) {
  // D = 2 sqrt(M K) = 20. The discrete step matrix then has real positive eigenvalues (its
  // discriminant is (h w)^3 (4 + h w) > 0): no oscillation, and from rest no overshoot at all.
  // Against the continuous closed form the first-order scheme errs by O(h w) |x0|; we allow
  // 0.5 h w |x0| = 5e-4 m (measured: 3.1e-4 m).
  double largest_x = 0;
  EXPECT_LT(CriticalResponseMaxError(20, &largest_x), 5e-4);
  EXPECT_LE(largest_x, 0.0);
  // The test can tell: 20% below critical damping the response overshoots p_d.
  CriticalResponseMaxError(16, &largest_x);
  EXPECT_GT(largest_x, 1e-4);
}

TEST(AdmittanceTest, ConstantTorqueAboutZFollowsTheFirstOrderResponse) {
  CartesianAdmittance admittance(kParams);
  const Eigen::Vector3d p0(0.4, -0.2, 1.0);
  admittance.Reset(At(p0));
  // m_WH = -0.2 z: the handle turns the hand with m = 0.2 N m about +z. c = D_r / M_r = 4 1/s.
  const double m = 0.2, D = 1, M = 0.25, c = D / M, h = 1e-3;
  const double rho = 1 - h * c;  // the discrete step's decay factor
  for (int k = 1; k <= 1000; ++k) {
    admittance.Update(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, -m), p0, h);
    const double t = k * h;
    // The scheme's own closed form, w_k = (m/D)(1 - rho^k), to rounding ...
    EXPECT_NEAR(admittance.w_WC().z(), (m / D) * (1 - std::pow(rho, k)), 1e-14) << "step " << k;
    // ... and the continuous w(t) = (m/D)(1 - e^-ct). rho^k = e^-ct e^-k delta with
    // delta = -ln(1 - hc) - hc <= (hc)^2 / (2 (1 - hc)), so the gap (m/D) e^-ct (1 - e^-k delta)
    // is at most (m/D) ct e^-ct hc / (2 (1 - hc)) <= (m/D) hc / (2 e (1 - hc)) = 1.4774e-4 rad/s.
    const double bound = (m / D) * h * c / (2 * std::exp(1.0) * (1 - h * c));
    EXPECT_NEAR(admittance.w_WC().z(), (m / D) * (1 - std::exp(-c * t)), bound) << "step " << k;
  }
  // Only about z; the hand point stays where it is (rotation about the grasp point).
  EXPECT_EQ(admittance.w_WC().x(), 0.0);
  EXPECT_EQ(admittance.w_WC().y(), 0.0);
  EXPECT_TRUE(NearEach(admittance.X_WC().translation(), p0, 0));
  // Turned about z by theta = h sum_k w_k = h (m/D) (N - rho (1 - rho^N) / (1 - rho)), N = 1000,
  // still a rotation (the exponential map with re-normalisation keeps R orthonormal).
  const double N = 1000;
  const double theta = h * (m / D) * (N - rho * (1 - std::pow(rho, N)) / (1 - rho));
  const Eigen::Matrix3d R_WC = admittance.X_WC().linear();
  EXPECT_TRUE(
      NearEach(R_WC, Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()).toRotationMatrix(), 1e-13));
  EXPECT_TRUE(NearEach(R_WC.transpose() * R_WC, Eigen::Matrix3d::Identity(), 1e-15));
}

TEST(AdmittanceTest, StableStepLimitByHandAndOnEitherSide) {
  // M = 1, K = 100, D = 20 (critical): (sqrt(400 + 400) - 20) / 100 = 0.2 (sqrt(2) - 1);
  // the rotation's 2 M_r / D_r = 0.5 is larger.
  AdmittanceParams params = kParams;
  params.mass_kg = 1;
  params.damping_Ns_per_m = 20;
  const double limit = AdmittanceStableStepLimit(params);
  EXPECT_NEAR(limit, 0.2 * (std::sqrt(2.0) - 1), 1e-15);
  // Rotation the tighter one: 2 * 0.25 / 10 = 0.05.
  AdmittanceParams heavy_rotation_damping = params;
  heavy_rotation_damping.rot_damping_Nms_per_rad = 10;
  EXPECT_NEAR(AdmittanceStableStepLimit(heavy_rotation_damping), 0.05, 1e-15);

  // 2% either side of the limit: the offset dies out below it and grows without bound above it.
  for (const double factor : {0.98, 1.02}) {
    CartesianAdmittance admittance(params);
    admittance.Reset(At(Eigen::Vector3d::Zero()));
    for (int step = 0; step < 2000; ++step) {
      admittance.Update(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                        Eigen::Vector3d(0.1, 0, 0), factor * limit);
    }
    const double offset = std::abs(admittance.X_WC().translation().x() - 0.1);
    if (factor < 1) {
      EXPECT_LT(offset, 1e-6);
    } else {
      EXPECT_GT(offset, 1.0);
    }
  }
}

TEST(AdmittanceTest, ResetOrthonormalisesAndStopsTheTwist) {
  CartesianAdmittance admittance(kParams);
  admittance.Update(Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(0.1, 0.2, 0.3),
                    Eigen::Vector3d::Zero(), 0.01);
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
  X_WC.linear() *= 1 + 1e-9;  // a slightly non-orthonormal input
  X_WC.translation() = Eigen::Vector3d(0.5, 0.6, 0.7);
  admittance.Reset(X_WC);
  EXPECT_TRUE(NearEach(admittance.v_WC(), Eigen::Vector3d::Zero(), 0));
  EXPECT_TRUE(NearEach(admittance.w_WC(), Eigen::Vector3d::Zero(), 0));
  EXPECT_TRUE(NearEach(admittance.X_WC().translation(), Eigen::Vector3d(0.5, 0.6, 0.7), 0));
  const Eigen::Matrix3d R_WC = admittance.X_WC().linear();
  EXPECT_TRUE(NearEach(R_WC.transpose() * R_WC, Eigen::Matrix3d::Identity(), 1e-15));
  EXPECT_TRUE(NearEach(
      R_WC, Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix(),
      1e-9));
}

TEST(AdmittanceTest, ValidateNamesFieldValueAndExpectation) {
  EXPECT_EQ(kParams.Validate(), kValid);
  EXPECT_EQ(AdmittanceParams{}.Validate(), Problem("mass_kg", "0", "a finite value > 0"));
  AdmittanceParams params = kParams;
  params.damping_Ns_per_m = -1;
  EXPECT_EQ(params.Validate(), Problem("damping_Ns_per_m", "-1", "a finite value > 0"));
  params = kParams;
  params.stiffness_N_per_m = std::nan("");
  EXPECT_EQ(params.Validate(), Problem("stiffness_N_per_m", "nan", "a finite value > 0"));
  params = kParams;
  params.rot_inertia_kgm2 = INFINITY;
  EXPECT_EQ(params.Validate(), Problem("rot_inertia_kgm2", "inf", "a finite value > 0"));
  params = kParams;
  params.rot_damping_Nms_per_rad = 0;
  EXPECT_EQ(params.Validate(), Problem("rot_damping_Nms_per_rad", "0", "a finite value > 0"));
  try {
    CartesianAdmittance admittance{params};
    ADD_FAILURE() << "no ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), "CartesianAdmittance");
    EXPECT_EQ(e.problem(), *params.Validate());
    EXPECT_STREQ(e.what(), "CartesianAdmittance: field 'rot_damping_Nms_per_rad': expected a "
                           "finite value > 0, got 0");
  }
}

TEST(AdmittanceTest, UpdateAllocatesNothing) {
  CartesianAdmittance admittance(kParams);
  admittance.Reset(At(Eigen::Vector3d(0.5, 0, 1)));
  test_support::AllocationCounter counter;
  for (int step = 0; step < 100; ++step) {
    admittance.Update(Eigen::Vector3d(1, -2, 0.5), Eigen::Vector3d(0.1, 0.05, -0.2),
                      Eigen::Vector3d(0.6, 0, 1), 0.001);
  }
  EXPECT_EQ(counter.Stop(), 0) << "CartesianAdmittance::Update allocated";
  EXPECT_GT(admittance.w_WC().norm(), 0);
  EXPECT_TRUE(admittance.X_WC().matrix().allFinite());
}

}  // namespace
}  // namespace ajar::controller
