// The mobile manipulator's control stack (sim/robot/src/mobile_robot_controller.cpp) on the
// shipped UR5's model, read by geometry/ alone, with parameters written here: the first commands
// at rest worked out by hand from eq. (3) and the tracking law, the tool load it removes from the
// wrist sensor's reading, the base's answer to the critical zone's field, and a control cycle that
// allocates nothing. (The same robot in Bullet scenes: tests/physics/mobile_arm_test.cpp.)
#include "ajar/robot/mobile_robot_controller.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>

#include "ajar/controller/config_error.h"
#include "ajar/geometry/base_zone.h"
#include "ajar/geometry/collision_world.h"
#include "allocation_counter.h"
#include "test_shapes.h"

namespace ajar::robot {
namespace {

using controller::VectorJ;

constexpr double kDt = 0.001;
const Eigen::Vector3d kGravity_W(0, 0, -9.81);
const std::string kUrdf = std::string(AJAR_SOURCE_DIR) + "/worlds/robots/ur5_mobile.urdf";

// Eq. (3)'s and the tracking law's numbers, the base off unless a test turns it on, the posture
// term off (its own tests are in controller/), and no damping in J^#: on this non-singular 6-joint
// arm J^# is J^-1, so the hand does exactly what the twist says.
ControllerParams Params() {
  ControllerParams p;
  p.pinv_damping = 0;
  p.setpoint_limit_margin_rad = 0.05;
  p.estimator.window_size = 10;
  p.estimator.deadband_m_per_s = 0.003;
  p.null_space.gain_per_s = 0;
  p.null_space.max_speed_rad_per_s = 0.5;
  p.startup_search.enabled = false;
  p.startup_search.stall_scale = 0.1;
  p.give_up.time_s = 1;
  p.give_up.travel_m = 0.002;
  MobileControllerParams m;
  m.admittance.mass_kg = 4;
  m.admittance.damping_Ns_per_m = 120;
  m.admittance.stiffness_N_per_m = 400;
  m.admittance.rot_inertia_kgm2 = 0.05;
  m.admittance.rot_damping_Nms_per_rad = 2;
  m.cartesian.nu_d_m_per_s = 0.1;
  m.cartesian.k_cor_per_s = 20;
  m.force_limit.limit_N = 60;
  m.force_limit.band_N = 5;
  m.tracking.gain_per_s = 20;
  m.tracking.max_error_m = 0.05;
  m.tracking.max_speed_m_per_s = 0.5;
  m.tracking.max_rate_rad_per_s = M_PI / 2;
  m.base.enabled = false;
  m.base.workspace.mode = controller::QualityMode::kAlways;
  m.base.repulsion.influence_m = 0.15;
  m.base.repulsion.gain_m_per_s = 0.3;
  m.zone.shape = geometry::BaseZoneParams::Shape::kBox;
  m.zone.margin_m = 0.1;
  m.zone.first_link = 3;
  p.mobile = m;
  return p;
}

// The platform's drives (worlds/mobile.yaml's numbers).
MobileBaseSpec Drives() {
  MobileBaseSpec base;
  base.platform_link = "mobile_base";
  base.max_speed_m_per_s = 0.3;
  base.max_yaw_rate_rad_per_s = M_PI / 6;
  base.max_accel_m_per_s2 = 0.5;
  base.max_yaw_accel_rad_per_s2 = M_PI / 3;
  return base;
}

// The base on with only the zone's field, reaching 1 m, on the last link alone (rigid with the
// hand).
ControllerParams ZoneFieldParams() {
  ControllerParams params = Params();
  MobileControllerParams& m = *params.mobile;
  m.base.enabled = true;
  m.base.workspace.gain_xy_m2_per_s = 0;
  m.base.workspace.gain_yaw_rad2_per_s = 0;
  m.base.repulsion.influence_m = 1.0;
  m.base.repulsion.gain_m_per_s = 0.05;
  m.zone.first_link = 6;
  return params;
}

// Drives that reach any command in one cycle: no ramp in the way.
MobileBaseSpec FastDrives() {
  MobileBaseSpec drives = Drives();
  drives.max_accel_m_per_s2 = 100;
  return drives;
}

class MobileRobotControllerTest : public ::testing::Test {
 protected:
  MobileRobotControllerTest()
      : chain_(geometry::KinematicChain::FromUrdfFile(kUrdf, "base_link", "grasp_point")),
        platform_(geometry::ReadPlatform(kUrdf, "mobile_base", "base_link")),
        sensor_(*chain_.PayloadBeyond("ft_sensor")),
        data_(chain_) {}

  // The URDF's ready posture (worlds/mobile.yaml's seed_posture_deg).
  static VectorJ Ready() {
    VectorJ q(6);
    q << -21, -104, 95, 9, 69, 0;
    return q * M_PI / 180;
  }

  // At rest at `q` with the platform at `base_pose_W`; the sensor reads the hand's weight alone
  // (the tool load) plus, applied by the robot at the grasp point E, the force f_WE (N, in W).
  RobotState AtRest(const VectorJ& q, const Eigen::Vector3d& base_pose_W,
                    const Eigen::Vector3d& f_WE = Eigen::Vector3d::Zero()) {
    RobotState state;
    state.q = q;
    state.qdot = VectorJ::Zero(6);
    state.has_wrench = true;
    state.has_base = true;
    state.base_pose_W = base_pose_W;
    Model(state);
    const Eigen::Isometry3d X_WS = data_.X_WL[sensor_.link_index] * sensor_.X_LS;
    const Eigen::Vector3d load_W = -sensor_.inertial_S.mass_kg * kGravity_W;
    const Eigen::Vector3d r_SC_W = X_WS.linear() * sensor_.inertial_S.p_LC;
    const Eigen::Vector3d r_SE_W = data_.X_WE.translation() - X_WS.translation();
    state.f_S = X_WS.linear().transpose() * (load_W + f_WE);
    state.m_S = X_WS.linear().transpose() * (r_SC_W.cross(load_W) + r_SE_W.cross(f_WE));
    return state;
  }

  // The robot's model at `state`: data_ and J_ (6 x 6) of the hand E in W.
  void Model(const RobotState& state) {
    const Eigen::Isometry3d X_WB = geometry::PlatformPoseFromPlanar(state.base_pose_W) * platform_.X_PA;
    geometry::ForwardKinematics(chain_, X_WB, state.q, &data_);
    J_.resize(6, 6);
    geometry::EndEffectorJacobian(chain_, data_, &J_);
  }

  geometry::KinematicChain chain_;
  geometry::PlatformModel platform_;
  geometry::Payload sensor_;
  geometry::KinematicsData data_;
  controller::Jacobian6 J_;
};

TaskHint Guess(const Eigen::Vector3d& d_W) {
  TaskHint hint;
  hint.initial_direction_W = d_W;
  return hint;
}

// The first cycle, at rest with the hand's weight the only reading: the tool load removed, the
// hand force is zero; p_d steps nu_d dt along the guess; eq. (3) accelerates C towards it,
// v_C = dt K_p nu_d dt / M_p, and moves it dt v_C; the arm is commanded C's velocity plus the
// tracking gain times its lead, v_C (1 + gain dt), and no rotation (no moment either).
TEST_F(MobileRobotControllerTest, TheFirstCommandAtRestIsEquationThreesStepOfTheFrame) {
  MobileRobotController controller(Params(), chain_, platform_, Drives(), sensor_, kGravity_W, kDt);
  const Eigen::Vector3d d_W(-1, 0, 0);
  const RobotState state = AtRest(Ready(), Eigen::Vector3d(-0.1, -0.35, 0));
  controller.Start(state, Guess(d_W));
  RobotCommand command;
  controller.Update(state, &command);
  EXPECT_EQ(command.mode, CommandMode::kJointVelocity);
  EXPECT_EQ(command.base_velocity_W, Eigen::Vector3d::Zero());  // the base is off
  const double v_C = kDt * 400 * 0.1 * kDt / 4;  // 1e-5 m/s
  controller::Twist6 expected;
  expected << v_C * (1 + 20 * kDt) * d_W, Eigen::Vector3d::Zero();
  Model(state);
  const controller::Twist6 twist = J_ * command.qdot_rad_per_s;
  // To rounding: C's lead of 1e-8 m is a difference of positions of about 1 m.
  EXPECT_LT((twist - expected).norm(), 1e-9 * v_C) << twist.transpose();
  // Without the tool load removed, the hand's 0.9 kg would push C at 0.9 g dt / M_p ~ 2e-3 m/s.
  EXPECT_DOUBLE_EQ(sensor_.inertial_S.mass_kg, 0.9);

  const ControllerTelemetry& t = controller.telemetry();
  EXPECT_EQ(t.f_hat_WE, Eigen::Vector3d::Zero());  // p_d was on the hand before the step
  EXPECT_EQ(t.exploration_scale, 1.0);
  EXPECT_LT((t.p_d_W - (data_.X_WE.translation() + 0.1 * kDt * d_W)).norm(), 1e-15);
  EXPECT_EQ(t.q_d, Ready());
  EXPECT_FALSE(t.estimate_valid);
  EXPECT_LT((t.d_hat_W - d_W).norm(), 1e-15);
  EXPECT_EQ(t.base_command_W, Eigen::Vector3d::Zero());

  // The second cycle, still at rest: p_d is one step ahead of the hand, f_hat = K_p nu_d dt d.
  controller.Update(state, &command);
  EXPECT_LT((controller.telemetry().f_hat_WE - 400 * 0.1 * kDt * d_W).norm(), 1e-12)
      << controller.telemetry().f_hat_WE.transpose();
}

// The robot pushing 5 N up and 3 N sideways at the hand, read through the sensor with the hand's
// weight: eq. (3) gives way to it, a_C = (-f_WH + K_p (p_d - p_C)) / M_p, and the moment the force
// has about the sensor is not a moment at the grasp point: no rotation is commanded.
TEST_F(MobileRobotControllerTest, TheHandForceIsTheReadingLessTheToolLoadAtTheGraspPoint) {
  MobileRobotController controller(Params(), chain_, platform_, Drives(), sensor_, kGravity_W, kDt);
  const Eigen::Vector3d d_W(-1, 0, 0), f_WE(0, 3, 5);
  const RobotState state = AtRest(Ready(), Eigen::Vector3d(-0.1, -0.35, 0), f_WE);
  controller.Start(state, Guess(d_W));
  RobotCommand command;
  controller.Update(state, &command);
  const Eigen::Vector3d v_C = kDt * (-f_WE + 400 * 0.1 * kDt * d_W) / 4;
  controller::Twist6 expected;
  expected << v_C * (1 + 20 * kDt), Eigen::Vector3d::Zero();
  Model(state);
  const controller::Twist6 twist = J_ * command.qdot_rad_per_s;
  EXPECT_LT((twist - expected).norm(), 1e-12 * v_C.norm()) << twist.transpose();
}

// The base on, the quality term off, one link checked (the last, rigid with the hand) and inside
// the field's reach: holding the hand still while the base translates by db moves every point of
// that link by -db relative to the platform and its zone, so the link's distance changes by
// -n . db: the field drives the base along -n (floor part), at gain (influence - d) / influence.
TEST_F(MobileRobotControllerTest, TheBaseMovesAgainstTheZonesNormalAtTheLink) {
  ControllerParams params = ZoneFieldParams();
  const MobileControllerParams& m = *params.mobile;
  const MobileBaseSpec drives = FastDrives();
  MobileRobotController controller(params, chain_, platform_, drives, sensor_, kGravity_W, kDt);
  const RobotState state = AtRest(Ready(), Eigen::Vector3d(-0.1, -0.35, 0));
  controller.Start(state, Guess(Eigen::Vector3d(-1, 0, 0)));
  RobotCommand command;
  controller.Update(state, &command);

  // The link's distance to the zone and the zone's normal there, from the robot's own model.
  Model(state);
  const geometry::BaseZone zone(chain_, platform_, m.zone);
  std::array<geometry::ZoneDistance, controller::kMaxZoneLinks> distances;
  ASSERT_EQ(zone.Distances(data_, geometry::PlatformPoseFromPlanar(state.base_pose_W), distances.data()), 1);
  const geometry::ZoneDistance& link = distances[0];
  ASSERT_EQ(link.link_index, 6);
  ASSERT_GT(link.distance_m, 0);
  ASSERT_LT(link.distance_m, 1.0);
  const Eigen::Vector2d away = -link.n_W.head<2>().normalized();
  const Eigen::Vector3d expected =
      0.05 * (1.0 - link.distance_m) * Eigen::Vector3d(away.x(), away.y(), 0);
  EXPECT_LT((command.base_velocity_W - expected).norm(), 1e-9)
      << command.base_velocity_W.transpose() << " vs " << expected.transpose();
  EXPECT_EQ(controller.telemetry().base_command_W, command.base_velocity_W);
  EXPECT_EQ(controller.telemetry().zone_active_links, 1);
  EXPECT_NEAR(controller.telemetry().min_zone_distance_m, link.distance_m, 1e-12);
}

// mobile.measured_force: the force limit acts on the wrist sensor's hand force. 62.5 N, 2.5 N past
// the 60 N limit with a 5 N band: s = (60 - 62.5) / 5 = -0.5, so p_d backs off at 0.5 nu_d, and
// the base (the zone test's set-up) moves at (1 - 2.5 / 5) = 0.5 of its law's command: the arm
// cannot be following it. At limit + band (65 N) the base stands. Off, the same reading leaves
// the static force K_p (p_d - p) = 0 in charge: s = 1, the base at its full command.
TEST_F(MobileRobotControllerTest, WithMeasuredForceTheLimitAndTheBaseActOnTheWristSensor) {
  ControllerParams params = ZoneFieldParams();
  MobileControllerParams& m = *params.mobile;
  const MobileBaseSpec drives = FastDrives();
  const Eigen::Vector3d d_W(-1, 0, 0), base_pose_W(-0.1, -0.35, 0);
  const auto first_cycle = [&](bool measured, double force_N, ControllerTelemetry* telemetry) {
    m.measured_force = measured;
    MobileRobotController controller(params, chain_, platform_, drives, sensor_, kGravity_W, kDt);
    const RobotState state = AtRest(Ready(), base_pose_W, Eigen::Vector3d(0, 0, force_N));
    controller.Start(state, Guess(d_W));
    RobotCommand command;
    controller.Update(state, &command);
    *telemetry = controller.telemetry();
    return command.base_velocity_W;
  };
  ControllerTelemetry t;
  const Eigen::Vector3d full = first_cycle(false, 62.5, &t);
  ASSERT_GT(full.norm(), 1e-3);
  EXPECT_EQ(t.exploration_scale, 1.0);
  EXPECT_EQ(t.f_hat_WE, Eigen::Vector3d::Zero());

  const Eigen::Vector3d half = first_cycle(true, 62.5, &t);
  EXPECT_LT((t.f_hat_WE - Eigen::Vector3d(0, 0, 62.5)).norm(), 1e-9) << t.f_hat_WE.transpose();
  EXPECT_NEAR(t.exploration_scale, -0.5, 1e-9);
  Model(AtRest(Ready(), base_pose_W));
  EXPECT_LT((t.p_d_W - (data_.X_WE.translation() - 0.5 * 0.1 * kDt * d_W)).norm(), 1e-12);
  EXPECT_LT((half - 0.5 * full).norm(), 1e-9) << half.transpose() << " vs " << full.transpose();
  EXPECT_EQ(first_cycle(true, 65, &t), Eigen::Vector3d::Zero());
  EXPECT_EQ(first_cycle(true, 40, &t), full);
}

TEST_F(MobileRobotControllerTest, WithoutTheMobileSectionOrWithTheObstacleFieldButNoMapItSaysWhy) {
  ControllerParams params = Params();
  params.mobile.reset();
  try {
    MobileRobotController(params, chain_, platform_, Drives(), sensor_, kGravity_W, kDt);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "the mobile manipulator's controller needs the parameter file's 'mobile' section");
  }
  params = Params();
  params.mobile->base.obstacles.enabled = true;
  params.mobile->base.obstacles.influence_m = 0.15;
  params.mobile->base.obstacles.gain_m_per_s = 0.3;
  try {
    MobileRobotController(params, chain_, platform_, Drives(), sensor_, kGravity_W, kDt);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "controller 'cartesian': the base's obstacle field (mobile.base.obstacles) "
                           "needs the robot's map of the world (ControllerContext::world_model)");
  }
}

// The whole robot-side cycle (model, estimator, eqs. (4)-(5), admittance, zone distances, the
// platform's distances to the map, base law, compensation, posture term) allocates nothing while
// the arm keeps out of the critical zone. The platform stands 8 cm from a cabinet (worlds/
// mobile.yaml's drawer cabinet): the obstacle field is active.
TEST_F(MobileRobotControllerTest, TheControlCycleDoesNotAllocate) {
  ControllerParams params = Params();
  params.pinv_damping = 0.01;
  params.null_space.gain_per_s = 0.5;
  MobileControllerParams& m = *params.mobile;
  m.base.enabled = true;
  m.base.workspace.gain_xy_m2_per_s = 20;
  m.base.workspace.gain_yaw_rad2_per_s = 5;
  m.base.obstacles.enabled = true;
  m.base.obstacles.influence_m = 0.15;
  m.base.obstacles.gain_m_per_s = 0.3;
  geometry::CollisionWorld map;
  map.AddShape("furniture/drawer_cabinet", test_support::Box(0.50, 0.50, 0.25),
               test_support::At(1.035, -0.75, 0.25));
  MobileRobotController controller(params, chain_, platform_, Drives(), sensor_, kGravity_W, kDt, &map);
  RobotState state = AtRest(Ready(), Eigen::Vector3d(0.40, -0.60, 0.0));
  state.qdot = VectorJ::Constant(6, 0.01);
  state.f_S = Eigen::Vector3d(1, 2, 3);
  controller.Start(state, Guess(Eigen::Vector3d(-1, 0, 0)));
  RobotCommand command;
  command.qdot_rad_per_s.resize(6);
  test_support::AllocationCounter counter;
  for (int cycle = 0; cycle < 200; ++cycle) {
    state.time_s += kDt;
    state.q += kDt * state.qdot;
    controller.Update(state, &command);
  }
  EXPECT_EQ(counter.Stop(), 0);
  EXPECT_TRUE(command.qdot_rad_per_s.allFinite());
  EXPECT_TRUE(command.base_velocity_W.allFinite());
  EXPECT_GT(controller.telemetry().min_zone_distance_m, 0.0);  // the allocation-free case
  EXPECT_GT(controller.telemetry().f_hat_WE.norm(), 0.0);      // it explored
  EXPECT_GE(controller.telemetry().active_obstacles, 1);
  EXPECT_LT(controller.telemetry().min_obstacle_distance_m, 0.15);
}

}  // namespace
}  // namespace ajar::robot
