// Where the parameter file's sections become the laws' structs (sim/robot/law_params.h): each
// value the file gives once reaches every law that needs it, and a law's problem is named by the
// file's field.
#include "ajar/robot/law_params.h"

#include <gtest/gtest.h>

#include "config_problem.h"

namespace ajar::robot {
namespace {

using test_support::kValid;
using test_support::Problem;

// Every value distinct, so that a value in the wrong place shows.
ControllerParams Params() {
  ControllerParams p;
  p.pinv_damping = 0.01;
  p.setpoint_limit_margin_rad = 0.03;
  p.estimator = {.window_size = 10, .deadband_m_per_s = 0.003,
                 .fallback = controller::ConstraintEstimatorParams::Fallback::kLastValid};
  p.impedance = {.stiffness_Nm_per_rad = 500, .damping_ratio = 0.7};
  p.force_limit = {.limit_N = 60, .band_N = 5};
  p.null_space = {.gain_per_s = 1.5, .max_speed_rad_per_s = 0.2};
  p.startup_search = {.enabled = true, .stall_time_s = 0.5, .stall_scale = 0.1,
                      .cone_rate_rad_per_s = 0.5, .max_cone_rad = 2.5,
                      .azimuth_rate_rad_per_s = 1.5, .handover_travel_m = 0.02};
  p.give_up = {.time_s = 4, .travel_m = 0.03};
  p.joint = {.kappa_d_N_per_s = 200, .k_cor_per_s = 50};
  p.follow = {.nu_d_m_per_s = 0.1, .k_cor_per_s = 40};
  MobileControllerParams m;
  m.admittance = {.mass_kg = 4, .damping_Ns_per_m = 120, .stiffness_N_per_m = 400,
                  .rot_inertia_kgm2 = 0.05, .rot_damping_Nms_per_rad = 2};
  m.cartesian = {.nu_d_m_per_s = 0.12, .k_cor_per_s = 20};
  m.force_limit = {.limit_N = 55, .band_N = 4};
  m.tracking = {.gain_per_s = 20, .max_error_m = 0.05, .max_speed_m_per_s = 0.5,
                .max_rate_rad_per_s = 1.5};
  m.base.enabled = true;
  m.base.workspace = {.mode = controller::QualityMode::kAlways, .gain_xy_m2_per_s = 20,
                      .gain_yaw_rad2_per_s = 5};
  m.base.repulsion = {.influence_m = 0.15, .gain_m_per_s = 0.3};
  m.base.obstacles = {.enabled = true, .influence_m = 0.12, .gain_m_per_s = 0.25};
  m.zone.first_link = 3;
  p.mobile = m;
  return p;
}

TEST(LawParamsTest, TheSetpointLawsShareTheFilesSections) {
  const ControllerParams p = Params();
  const controller::JointSetpointParams joint = JointLaw(p);
  EXPECT_EQ(joint.kappa_d_N_per_s, 200);
  EXPECT_EQ(joint.k_cor_per_s, 50);
  EXPECT_EQ(joint.pinv_damping, 0.01);
  EXPECT_EQ(joint.force_limit.limit_N, 60);
  EXPECT_EQ(joint.force_limit.band_N, 5);
  EXPECT_EQ(joint.null_space.gain_per_s, 1.5);
  EXPECT_EQ(joint.null_space.pinv_damping, 0.01);
  EXPECT_EQ(joint.null_space.max_speed_rad_per_s, 0.2);
  const controller::FollowSetpointParams follow = FollowLaw(p);
  EXPECT_EQ(follow.cartesian.nu_d_m_per_s, 0.1);
  EXPECT_EQ(follow.cartesian.k_cor_per_s, 40);
  EXPECT_EQ(follow.cartesian.pinv_damping, 0.01);
  EXPECT_EQ(follow.force_limit.limit_N, 60);
  EXPECT_EQ(follow.null_space.max_speed_rad_per_s, 0.2);
  EXPECT_EQ(follow.null_space.pinv_damping, 0.01);
}

TEST(LawParamsTest, TheStallMonitorTakesTheSearchsStallScale) {
  const controller::StallMonitorParams give_up = GiveUpLaw(Params());
  EXPECT_EQ(give_up.time_s, 4);
  EXPECT_EQ(give_up.travel_m, 0.03);
  EXPECT_EQ(give_up.stall_scale, 0.1);  // startup_search.stall_scale
}

TEST(LawParamsTest, TheBaselineRunsWithoutTheSearch) {
  const ControllerParams p = Params();
  EXPECT_TRUE(StartupSearchLaw(p, ControllerKind::kJoint).enabled);
  EXPECT_TRUE(StartupSearchLaw(p, ControllerKind::kCartesian).enabled);
  EXPECT_FALSE(StartupSearchLaw(p, ControllerKind::kFollow).enabled);
  EXPECT_EQ(StartupSearchLaw(p, ControllerKind::kFollow).max_cone_rad, 2.5);
}

TEST(LawParamsTest, TheMobileLawsTakePinvDampingAndTheRobotsLimits) {
  const ControllerParams p = Params();
  const controller::CartesianSetpointParams cartesian = MobileCartesianLaw(*p.mobile, p.pinv_damping);
  EXPECT_EQ(cartesian.nu_d_m_per_s, 0.12);
  EXPECT_EQ(cartesian.k_cor_per_s, 20);
  EXPECT_EQ(cartesian.pinv_damping, 0.01);
  MobileBaseSpec base;
  base.max_speed_m_per_s = 0.3;
  base.max_yaw_rate_rad_per_s = 0.5;
  base.max_accel_m_per_s2 = 0.6;
  base.max_yaw_accel_rad_per_s2 = 0.9;
  const controller::JointLimits arm{controller::VectorJ::Constant(2, -1), controller::VectorJ::Constant(2, 1)};
  const controller::BaseLawParams law = BaseLaw(*p.mobile, p.pinv_damping, base, arm);
  EXPECT_EQ(law.quality.gain_xy_m2_per_s, 20);
  EXPECT_EQ(law.zone.influence_m, 0.15);
  EXPECT_EQ(law.obstacles.influence_m, 0.12);
  EXPECT_EQ(law.limits.max_speed_m_per_s, 0.3);
  EXPECT_EQ(law.limits.max_yaw_rate_rad_per_s, 0.5);
  EXPECT_EQ(law.limits.max_accel_m_per_s2, 0.6);
  EXPECT_EQ(law.limits.max_yaw_accel_rad_per_s2, 0.9);
  EXPECT_EQ(law.arm_limits.upper, arm.upper);
  EXPECT_EQ(law.pinv_damping, 0.01);
  EXPECT_EQ(law.Validate(), kValid);
}

// A law's problem comes back named by the parameter file's field, not the law's.
TEST(LawParamsTest, ValidateNamesTheFilesField) {
  EXPECT_EQ(ValidateControllerParams(Params()), kValid);
  ControllerParams p = Params();
  p.pinv_damping = -1;  // the joint law's own pinv_damping, and its projector's
  EXPECT_EQ(ValidateControllerParams(p), Problem("pinv_damping", "-1", "a finite value >= 0"));
  p = Params();
  p.joint.kappa_d_N_per_s = 0;
  EXPECT_EQ(ValidateControllerParams(p), Problem("joint.kappa_d_N_per_s", "0", "a finite value > 0"));
  p = Params();
  p.follow.k_cor_per_s = -2;
  EXPECT_EQ(ValidateControllerParams(p), Problem("follow.k_cor_per_s", "-2", "a finite value >= 0"));
  p = Params();
  p.null_space.max_speed_rad_per_s = 0;
  EXPECT_EQ(ValidateControllerParams(p),
            Problem("null_space.max_speed_rad_per_s", "0", "a finite value > 0"));
  p = Params();
  p.startup_search.stall_scale = 1;  // the search's and the stall monitor's
  EXPECT_EQ(ValidateControllerParams(p), Problem("startup_search.stall_scale", "1", "a value in [-1, 1)"));
  p = Params();
  p.give_up.travel_m = 0;
  EXPECT_EQ(ValidateControllerParams(p), Problem("give_up.travel_m", "0", "a finite value > 0"));
  p = Params();
  p.impedance.stiffness_Nm_per_rad = -5;
  EXPECT_EQ(ValidateControllerParams(p),
            Problem("impedance.stiffness_Nm_per_rad", "-5", "a finite value > 0"));
  p = Params();
  p.mobile->tracking.max_error_m = 0;
  EXPECT_EQ(ValidateControllerParams(p),
            Problem("mobile.tracking.max_error_m", "0", "a finite value > 0"));
  p = Params();
  p.mobile->base.workspace.mode = controller::QualityMode::kNearLimits;  // needs a band now
  EXPECT_EQ(ValidateControllerParams(p), Problem("mobile.base.workspace.band", "0", "a finite value > 0"));
}

// Eq. (3)'s explicit integration: stable for h D_r < 2 M_r, here h < 2 * 0.05 / 2 = 0.05 s (the
// translation allows (sqrt(120^2 + 4 * 4 * 400) - 120) / 400 = 0.0606 s).
TEST(LawParamsTest, TheAdmittanceIsCheckedAtTheControlPeriod) {
  const ControllerParams p = Params();
  EXPECT_EQ(ValidateMobileParams(*p.mobile, std::nullopt), kValid);
  EXPECT_EQ(ValidateMobileParams(*p.mobile, 0.049), kValid);
  const ConfigCheck unstable = ValidateMobileParams(*p.mobile, 0.05);
  ASSERT_TRUE(unstable);
  EXPECT_EQ(unstable->field, "admittance");
  EXPECT_EQ(unstable->value, "a control period of 0.05 s");
  EXPECT_EQ(unstable->expected, "a period below 0.05 s");
  EXPECT_EQ(ValidateControllerParams(p, 0.05)->field, "mobile.admittance");
}

}  // namespace
}  // namespace ajar::robot
