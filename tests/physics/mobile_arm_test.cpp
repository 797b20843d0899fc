// The mobile manipulator in single Bullet scenes (worlds/mobile.yaml's UR5 on its platform): the
// arm where the robot's model puts it, the platform's drives, the arm's joint servo and the wrist
// force/torque sensor. (Its controller, without the simulator: tests/robot/mobile_robot_controller_test.cpp.)
#include <gtest/gtest.h>

#include <cmath>

#include "ajar/config/world_file.h"
#include "ajar/physics/bullet_world.h"
#include "ajar/robot/joint_layers.h"
#include "ajar/robot/robot_model.h"
#include "test_worlds.h"

namespace ajar::physics {

using config::LoadWorldFile;
using config::MechanismSpec;
using config::WorldSpec;
using robot::JointServo;
using robot::MobileBaseSpec;
using robot::LoadRobotChain;
using robot::LoadRobotPlatform;
using robot::LoadWristSensor;
using controller::VectorJ;

namespace {

class MobileArmSceneTest : public ::testing::Test {
 protected:
  MobileArmSceneTest()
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

TEST_F(MobileArmSceneTest, ArmLinksSitWhereTheModelPutsThemOnAYawedPlatform) {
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
TEST_F(MobileArmSceneTest, PlatformFollowsItsVelocityTarget) {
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

TEST_F(MobileArmSceneTest, ServoHoldsTheArmAgainstGravityAndTracksAVelocity) {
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
TEST_F(MobileArmSceneTest, WristSensorReadsTheHandsWeightAndTheGraspForce) {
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

}  // namespace
}  // namespace ajar::physics
