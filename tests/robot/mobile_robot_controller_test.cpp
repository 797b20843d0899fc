// The mobile manipulator's pieces in single Bullet scenes: the platform's drives, the wrist
// force/torque sensor, the arm's joint servo, and its controller's real-time contract.
#include <gtest/gtest.h>

#include <cmath>

#include "ajar/config/world_file.h"
#include "ajar/physics/bullet_world.h"
#include "ajar/robot/joint_layers.h"
#include "ajar/robot/mobile_robot_controller.h"
#include "ajar/robot/robot_model.h"
#include "ajar/robot/start_grasp.h"
#include "ajar/sim/world_model.h"
#include "allocation_counter.h"
#include "test_worlds.h"

namespace ajar::robot {

using config::LoadWorldFile;
using config::MechanismSpec;
using config::WorldSpec;
using physics::ArmReading;
using physics::BaseReading;
using physics::BulletWorld;
using physics::WrenchReading;
using sim::BuildCollisionWorld;
using controller::VectorJ;
using config::LoadWorldFile;
using config::MechanismSpec;
using config::WorldSpec;
using physics::ArmReading;
using physics::BaseReading;
using physics::BulletWorld;
using physics::WrenchReading;

namespace {

class MobileRobotTest : public ::testing::Test {
 protected:
  MobileRobotTest()
      : world_(LoadWorldFile(sim::testing::MobileWorldPath())),
        chain_(LoadRobotChain(world_.robot)),
        platform_(LoadRobotPlatform(world_.robot)),
        sensor_(LoadWristSensor(world_.robot, chain_)) {}

  VectorJ ReadyPosture() const {
    VectorJ q(6);
    for (int i = 0; i < 6; ++i) q[i] = world_.robot.seed_posture_rad[i];
    return q;
  }

  // Steps `steps` times with the servo holding the arm (zero velocity command) and the platform
  // driven at base_velocity_W.
  void Run(BulletWorld* sim, JointServo* servo, const Eigen::Vector3d& base_velocity_W, int steps) {
    const VectorJ zero = VectorJ::Zero(6);
    for (int k = 0; k < steps; ++k) {
      const ArmReading arm = sim->ReadArm();
      sim->SetArmTorques(servo->Update(arm.q, arm.qdot, zero, sim->PlatformPose() * platform_.X_PA));
      sim->SetBaseVelocity(base_velocity_W);
      sim->Step();
    }
  }

  WorldSpec world_;
  geometry::KinematicChain chain_;
  geometry::PlatformModel platform_;
  geometry::Payload sensor_;
};

TEST_F(MobileRobotTest, ArmLinksSitWhereTheModelPutsThemOnAYawedPlatform) {
  MobileBaseSpec base = *world_.robot.mobile_base;
  base.X_WP = Eigen::Translation3d(0.4, -0.2, 0) * Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ());
  BulletWorld sim(world_.gravity_W, world_.time_step_s);
  sim.AddMobileArm(chain_, platform_, base, ReadyPosture());
  geometry::KinematicsData data(chain_);
  geometry::ForwardKinematics(chain_, base.X_WP * platform_.X_PA, ReadyPosture(), &data);
  for (int k = 0; k <= chain_.num_joints(); ++k) {
    EXPECT_LT((sim.ArmLinkPose(k).translation() - data.X_WL[k].translation()).norm(), 1e-9) << k;
    EXPECT_LT((sim.ArmLinkPose(k).linear() - data.X_WL[k].linear()).norm(), 1e-9) << k;
  }
  const BaseReading odometry = sim.ReadBase();
  EXPECT_LT((odometry.pose_W - Eigen::Vector3d(0.4, -0.2, 0.7)).norm(), 1e-12);
  EXPECT_LT((sim.PlatformPose().matrix() - base.X_WP.matrix()).norm(), 1e-12);
}

// Regression: Bullet solves a joint motor only in its link collider's island; carriages without
// a collider left the platform standing whatever it was told.
TEST_F(MobileRobotTest, PlatformFollowsItsVelocityTarget) {
  BulletWorld sim(world_.gravity_W, world_.time_step_s);
  sim.AddMobileArm(chain_, platform_, *world_.robot.mobile_base, ReadyPosture());
  JointServo servo(chain_, world_.robot.servo, world_.gravity_W, world_.time_step_s);
  servo.Reset(ReadyPosture());
  const Eigen::Vector3d v_W(0.2, -0.1, 0.3);
  Run(&sim, &servo, v_W, 500);
  const BaseReading odometry = sim.ReadBase();
  EXPECT_LT((odometry.velocity_W - v_W).norm(), 1e-6) << odometry.velocity_W.transpose();
  // 500 steps at the target from the first (the drives' bound, 2000 N, reaches it in one step).
  const Eigen::Vector3d start(-0.10, -0.35, 0.0);
  EXPECT_LT((odometry.pose_W - (start + 0.5 * v_W)).norm(), 1e-3) << odometry.pose_W.transpose();
}

TEST_F(MobileRobotTest, ServoHoldsTheArmAgainstGravityAndTracksAVelocity) {
  BulletWorld sim(world_.gravity_W, world_.time_step_s);
  sim.AddMobileArm(chain_, platform_, *world_.robot.mobile_base, ReadyPosture());
  JointServo servo(chain_, world_.robot.servo, world_.gravity_W, world_.time_step_s);
  servo.Reset(ReadyPosture());
  Run(&sim, &servo, Eigen::Vector3d::Zero(), 500);
  EXPECT_LT((sim.ReadArm().q - ReadyPosture()).cwiseAbs().maxCoeff(), 1e-4);
  VectorJ qdot_cmd(6);
  qdot_cmd << 0.2, -0.1, 0.1, 0.3, -0.2, 0.5;
  for (int k = 0; k < 1000; ++k) {
    const ArmReading arm = sim.ReadArm();
    sim.SetArmTorques(servo.Update(arm.q, arm.qdot, qdot_cmd, sim.PlatformPose() * platform_.X_PA));
    sim.Step();
  }
  const ArmReading arm = sim.ReadArm();
  EXPECT_LT((arm.qdot - qdot_cmd).cwiseAbs().maxCoeff(), 1e-3) << arm.qdot.transpose();
  // After 1 s the joints are where the integrated command says, to within the servo's lag.
  EXPECT_LT((arm.q - (ReadyPosture() + qdot_cmd)).cwiseAbs().maxCoeff(), 2e-3);
}

// The sensor reports the wrench that holds the hand: its weight with nothing grasped, and the
// weight plus the grasp force with a slider of known mass hanging from the hand.
TEST_F(MobileRobotTest, WristSensorReadsTheHandsWeightAndTheGraspForce) {
  const double g = -world_.gravity_W.z();
  const double hand_kg = sensor_.inertial_S.mass_kg;
  geometry::KinematicsData data(chain_);
  const auto wrench_W = [&](const BulletWorld& sim) {
    geometry::ForwardKinematics(chain_, sim.PlatformPose() * platform_.X_PA, sim.ReadArm().q, &data);
    const Eigen::Isometry3d X_WS = data.X_WL[sensor_.link_index] * sensor_.X_LS;
    const WrenchReading w = sim.ReadWrench();
    return std::make_pair(Eigen::Vector3d(X_WS.linear() * w.f_S), Eigen::Vector3d(X_WS.linear() * w.m_S));
  };
  {
    BulletWorld sim(world_.gravity_W, world_.time_step_s);
    sim.AddMobileArm(chain_, platform_, *world_.robot.mobile_base, ReadyPosture());
    sim.AddWristSensor(sensor_);
    JointServo servo(chain_, world_.robot.servo, world_.gravity_W, world_.time_step_s);
    servo.Reset(ReadyPosture());
    Run(&sim, &servo, Eigen::Vector3d::Zero(), 300);
    const auto [f_W, m_W] = wrench_W(sim);
    EXPECT_LT((f_W - Eigen::Vector3d(0, 0, hand_kg * g)).norm(), 1e-3) << f_W.transpose();
    // Torque about the sensor: the weight acts at the hand's COM, 0.06 m out along the flange
    // axis (horizontal, +x in the ready posture): m = r x f = (0.06, 0, 0) x (0, 0, m g).
    const Eigen::Vector3d r_W = data.X_WL[sensor_.link_index].linear() * sensor_.X_LS.linear() *
                                sensor_.inertial_S.p_LC;
    EXPECT_LT((m_W - r_W.cross(Eigen::Vector3d(0, 0, hand_kg * g))).norm(), 1e-4) << m_W.transpose();
    EXPECT_NEAR(r_W.x(), 0.06, 1e-6);
  }
  {
    // A 2 kg slider on a vertical axis, its handle at the grasp point, nothing else holding it.
    BulletWorld sim(world_.gravity_W, world_.time_step_s);
    sim.AddMobileArm(chain_, platform_, *world_.robot.mobile_base, ReadyPosture());
    sim.AddWristSensor(sensor_);
    geometry::ForwardKinematics(chain_, world_.robot.X_WB, ReadyPosture(), &data);
    MechanismSpec slider;
    slider.name = "slider";
    slider.type = MechanismSpec::Type::kPrismatic;
    slider.axis_W = Eigen::Vector3d::UnitZ();
    slider.p_WH = data.X_WE.translation();
    slider.SetBox(Eigen::Vector3d(0.05, 0.05, 0.05),
                  Eigen::Isometry3d(Eigen::Translation3d(slider.p_WH + Eigen::Vector3d(0.1, 0, 0))), 2.0);
    slider.lower = -1;
    slider.upper = 1;
    sim.AddMechanism(slider);
    sim.Grasp(0);
    JointServo servo(chain_, world_.robot.servo, world_.gravity_W, world_.time_step_s);
    servo.Reset(ReadyPosture());
    Run(&sim, &servo, Eigen::Vector3d::Zero(), 500);
    const auto [f_W, m_W] = wrench_W(sim);
    // The slider's joint takes what the sagging arm pushes sideways; its weight is all the hand
    // carries upwards. The sensor adds the hand's own weight to the grasp force.
    EXPECT_NEAR(sim.GraspForce_W().z(), 2.0 * g, 1e-3) << sim.GraspForce_W().transpose();
    EXPECT_LT((f_W - sim.GraspForce_W() - Eigen::Vector3d(0, 0, hand_kg * g)).norm(), 1e-3)
        << f_W.transpose();
  }
}

// The whole robot-side cycle (model, estimator, eqs. (4)-(5), admittance, zone distances, the
// platform's distances to the map, base law, compensation) allocates nothing while the arm keeps
// out of the critical zone. The platform stands 8 cm from the drawer's cabinet: the obstacle
// field is active.
TEST_F(MobileRobotTest, ControlCycleDoesNotAllocate) {
  const geometry::CollisionWorld map = BuildCollisionWorld(world_);
  MobileRobotController controller(world_.params, chain_, platform_, *world_.robot.mobile_base,
                                   sensor_, world_.gravity_W, world_.time_step_s, &map);
  RobotState state;
  state.q = ReadyPosture();
  state.qdot = VectorJ::Constant(6, 0.01);
  state.has_wrench = true;
  state.f_S = Eigen::Vector3d(1, 2, 3);
  state.has_base = true;
  state.base_pose_W = Eigen::Vector3d(0.40, -0.60, 0.0);
  TaskHint hint;
  hint.initial_direction_W = Eigen::Vector3d(-1, 0, 0);
  controller.Start(state, hint);
  RobotCommand command;
  command.qdot_rad_per_s.resize(6);
  test_support::AllocationCounter counter;
  for (int cycle = 0; cycle < 200; ++cycle) {
    state.time_s += 0.001;
    state.q += 0.001 * state.qdot;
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

TEST_F(MobileRobotTest, TheObstacleFieldNeedsAMap) {
  EXPECT_THROW(MobileRobotController(world_.params, chain_, platform_, *world_.robot.mobile_base,
                                     sensor_, world_.gravity_W, world_.time_step_s),
               ConfigError);
}

// At the start nothing moves: the controller commands no motion until the set-point has left the
// hand (the admittance frame starts on it, and so does p_d).
TEST_F(MobileRobotTest, StartsAtRestOnTheHand) {
  const geometry::CollisionWorld map = BuildCollisionWorld(world_);
  MobileRobotController controller(world_.params, chain_, platform_, *world_.robot.mobile_base,
                                   sensor_, world_.gravity_W, world_.time_step_s, &map);
  RobotState state;
  state.q = ReadyPosture();
  state.qdot = VectorJ::Zero(6);
  state.has_wrench = true;
  state.has_base = true;
  state.base_pose_W = Eigen::Vector3d(-0.1, -0.35, 0.0);
  // The sensor holds the hand's weight: that is the tool load, no force on the environment.
  geometry::KinematicsData data(chain_);
  geometry::ForwardKinematics(chain_, world_.robot.X_WB, state.q, &data);
  const Eigen::Isometry3d X_WS = data.X_WL[sensor_.link_index] * sensor_.X_LS;
  const Eigen::Vector3d load_W = -sensor_.inertial_S.mass_kg * world_.gravity_W;
  state.f_S = X_WS.linear().transpose() * load_W;
  state.m_S = X_WS.linear().transpose() *
              (X_WS.linear() * sensor_.inertial_S.p_LC).cross(load_W);
  TaskHint hint;
  hint.initial_direction_W = Eigen::Vector3d(-1, 0, 0);
  controller.Start(state, hint);
  RobotCommand command;
  controller.Update(state, &command);
  EXPECT_EQ(controller.telemetry().f_hat_WE, Eigen::Vector3d::Zero());
  // The second cycle sees p_d one exploration step nu_d dt ahead of the still hand, along the
  // guess: f_hat = K_p nu_d dt. The hand is commanded no faster than p_d moves.
  controller.Update(state, &command);
  const double nu_d = world_.params.mobile->cartesian.nu_d_m_per_s;
  const double K_p = world_.params.mobile->admittance.stiffness_N_per_m;
  const Eigen::Vector3d f_expected = K_p * nu_d * world_.time_step_s * hint.initial_direction_W;
  EXPECT_LT((controller.telemetry().f_hat_WE - f_expected).norm(), 1e-9)
      << controller.telemetry().f_hat_WE.transpose();
  controller::Jacobian6 J(6, 6);
  geometry::EndEffectorJacobian(chain_, data, &J);
  const Eigen::Vector3d v_WE = J.topRows<3>() * command.qdot_rad_per_s;
  EXPECT_LT(v_WE.norm(), nu_d) << v_WE.transpose();
}

}  // namespace
}  // namespace ajar::robot
