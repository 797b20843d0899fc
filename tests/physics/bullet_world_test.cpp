#include "ajar/physics/bullet_world.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>

#include "ajar/config/world_file.h"
#include "ajar/geometry/kinematic_chain.h"
#include "ajar/robot/robot_model.h"
#include "allocation_counter.h"
#include "test_worlds.h"

namespace ajar::physics {

using config::FurnitureSpec;
using config::MechanismSpec;
using controller::VectorJ;
using config::FurnitureSpec;
using config::MechanismSpec;

namespace {

const Eigen::Vector3d kGravity(0, 0, -9.81);
constexpr double kDt = 0.001;

geometry::KinematicChain LoadLwr() {
  return geometry::KinematicChain::FromUrdfFile(sim::testing::SourcePath("worlds/robots/lwr4.urdf"),
                                                "lwr_base", "lwr_ee");
}

Eigen::Isometry3d SomeBasePose() {
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.translation() = Eigen::Vector3d(0.1, -0.2, 0.3);
  X_WB.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d(0.2, 0.3, 1).normalized()).toRotationMatrix();
  return X_WB;
}

// A mechanism with nothing but the fields under test set.
MechanismSpec Slider(const Eigen::Vector3d& axis_W, double mass_kg, double friction_N) {
  MechanismSpec s;
  s.name = "slider";
  s.type = MechanismSpec::Type::kPrismatic;
  s.axis_W = axis_W.normalized();
  s.p_WH = Eigen::Vector3d(0.6, 0.0, 0.5);
  s.SetBox(Eigen::Vector3d(0.2, 0.2, 0.2), Eigen::Isometry3d(Eigen::Translation3d(0.7, 0.0, 0.5)), mass_kg);
  s.friction = friction_N;
  s.lower = -2;
  s.upper = 2;
  s.target = 1;
  s.time_limit_s = 1;
  return s;
}

// The LWR's pose of the held-slider tests, its hand over the slider's handle.
VectorJ HoldingPose() {
  VectorJ q(7);
  q << 0.0, 0.6, 0.0, 1.2, 0.0, -0.4, 0.0;
  return q;
}

// A 4 kg vertical slider whose handle is the hand of `chain` at HoldingPose().
MechanismSpec SliderAtTheHand(const geometry::KinematicChain& chain) {
  geometry::KinematicsData data(chain);
  geometry::ForwardKinematics(chain, Eigen::Isometry3d::Identity(), HoldingPose(), &data);
  MechanismSpec slider = Slider(Eigen::Vector3d::UnitZ(), 4.0, 0.0);
  slider.p_WH = data.X_WE.translation();
  slider.SetBox(Eigen::Vector3d(0.2, 0.2, 0.2),
                Eigen::Isometry3d(Eigen::Translation3d(slider.p_WH + Eigen::Vector3d(0.15, 0, 0))),
                4.0);
  return slider;
}

// One step of an arm (base at the origin) whose torques carry only itself, g(q).
void StepCarryingItself(const geometry::KinematicChain& chain, BulletWorld* world) {
  geometry::KinematicsData data(chain);
  VectorJ g(chain.num_joints());
  geometry::ForwardKinematics(chain, Eigen::Isometry3d::Identity(), world->ReadArm().q, &data);
  geometry::GravityTorques(chain, data, kGravity, &g);
  world->SetArmTorques(g);
  world->Step();
}

TEST(BulletWorldTest, ArmLinkPosesMatchTheKinematicModel) {
  const geometry::KinematicChain chain = LoadLwr();
  const int n = chain.num_joints();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  geometry::KinematicsData data(chain);
  for (int trial = 0; trial < 5; ++trial) {
    VectorJ q(n);
    for (int i = 0; i < n; ++i) q[i] = 0.9 * chain.joints()[i].upper * unit(rng);
    BulletWorld world(kGravity, kDt);
    world.AddArm(chain, SomeBasePose(), q);
    geometry::ForwardKinematics(chain, SomeBasePose(), q, &data);
    for (int k = 0; k <= n; ++k) {
      const Eigen::Isometry3d X_bullet = world.ArmLinkPose(k);
      EXPECT_LT((X_bullet.translation() - data.X_WL[k].translation()).norm(), 1e-9) << "link " << k;
      EXPECT_LT((X_bullet.linear() - data.X_WL[k].linear()).norm(), 1e-9) << "link " << k;
    }
    const ArmReading reading = world.ReadArm();
    EXPECT_LT((reading.q - q).norm(), 1e-12);
  }
}

TEST(BulletWorldTest, ModelGravityTorquesHoldTheSimulatedArmStill) {
  const geometry::KinematicChain chain = LoadLwr();
  const int n = chain.num_joints();
  VectorJ q0(n);
  q0 << 0.3, 0.7, -0.4, 1.1, 0.5, -0.6, 0.2;
  BulletWorld world(kGravity, kDt);
  world.AddArm(chain, Eigen::Isometry3d::Identity(), q0);
  geometry::KinematicsData data(chain);
  VectorJ g(n);
  for (int step = 0; step < 1000; ++step) {
    geometry::ForwardKinematics(chain, Eigen::Isometry3d::Identity(), world.ReadArm().q, &data);
    geometry::GravityTorques(chain, data, kGravity, &g);
    world.SetArmTorques(g);
    world.Step();
  }
  // Without compensation the arm falls by radians in a second; with it, it drifts by nothing.
  EXPECT_LT((world.ReadArm().q - q0).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_NEAR(world.time_s(), 1.0, 1e-9);
}

TEST(BulletWorldTest, UncompensatedArmFalls) {
  const geometry::KinematicChain chain = LoadLwr();
  VectorJ q0(7);
  q0 << 0.0, 0.7, 0.0, 0.5, 0.0, 0.0, 0.0;
  BulletWorld world(kGravity, kDt);
  world.AddArm(chain, Eigen::Isometry3d::Identity(), q0);
  for (int step = 0; step < 200; ++step) world.Step();
  EXPECT_GT(world.ReadArm().q[1] - q0[1], 0.05);  // J2 tips further forward under gravity
}

// A 4 kg vertical slider held by the arm: the arm's torques are g(q) plus J_p^T of the weight,
// so the grasp must carry exactly the weight, upwards. This pins down the sign, frame and scale of
// GraspForce_W().
TEST(BulletWorldTest, GraspForceIsTheForceTheRobotAppliesToTheHandle) {
  const geometry::KinematicChain chain = LoadLwr();
  const int n = chain.num_joints();
  geometry::KinematicsData data(chain);
  BulletWorld world(kGravity, kDt);
  world.AddArm(chain, Eigen::Isometry3d::Identity(), HoldingPose());
  const int index = world.AddMechanism(SliderAtTheHand(chain));
  world.Grasp(index);
  const Eigen::Vector3d weight_support_W(0, 0, 4.0 * 9.81);
  geometry::Jacobian6 J(6, n);
  VectorJ g(n);
  for (int step = 0; step < 300; ++step) {
    geometry::ForwardKinematics(chain, Eigen::Isometry3d::Identity(), world.ReadArm().q, &data);
    geometry::EndEffectorJacobian(chain, data, &J);
    geometry::GravityTorques(chain, data, kGravity, &g);
    world.SetArmTorques(g + J.topRows<3>().transpose() * weight_support_W);
    world.Step();
  }
  EXPECT_LT((world.GraspForce_W() - weight_support_W).norm(), 0.01 * weight_support_W.norm())
      << world.GraspForce_W().transpose();
  EXPECT_LT(std::abs(world.ReadMechanism(index).q), 1e-4);
  EXPECT_LT(world.GraspError_m(), 1e-4);
}

// A 4 kg vertical slider on its closed stop (lower = 0), held by a hand whose arm carries only
// itself, g(q): the stop's spring carries the weight at the closed pose, q = 0, so once the grasp
// wakes the slider nothing sinks and the hand carries nothing, from the first step. (A rigid stop
// passes this too; a compliant one not set back by the weight sinks 78 um under the hand.)
TEST(BulletWorldTest, AMechanismRestsOnItsClosedStopAtTheClosedPose) {
  const geometry::KinematicChain chain = LoadLwr();
  MechanismSpec sash = SliderAtTheHand(chain);
  sash.lower = 0;
  BulletWorld world(kGravity, kDt);
  world.AddArm(chain, Eigen::Isometry3d::Identity(), HoldingPose());
  const int index = world.AddMechanism(sash);
  world.Grasp(index);
  double largest_grasp_force_N = 0;
  for (int step = 0; step < 500; ++step) {
    StepCarryingItself(chain, &world);
    ASSERT_NEAR(world.ReadMechanism(index).q, 0.0, 1e-8) << "step " << step;
    largest_grasp_force_N = std::max(largest_grasp_force_N, world.GraspForce_W().norm());
  }
  EXPECT_LT(largest_grasp_force_N, 0.05);  // against 39 N of weight
  EXPECT_LT(world.GraspError_m(), 1e-6);
}

// The same held slider let fall 1 cm onto its closed stop, at 0.3 m/s. A rigid stop would halt
// slider and arm within one 1 ms step; this one's damping, engaged within the last millimetre,
// spreads the landing over several steps, does not throw the slider back up, and it ends where
// the spring holds the weight.
TEST(BulletWorldTest, AHeldMechanismLandsOnItsStopOverSeveralStepsWithoutABounce) {
  const geometry::KinematicChain chain = LoadLwr();
  MechanismSpec sash = SliderAtTheHand(chain);
  sash.lower = -0.01;
  BulletWorld world(kGravity, kDt);
  world.AddArm(chain, Eigen::Isometry3d::Identity(), HoldingPose());
  const int index = world.AddMechanism(sash);
  world.Grasp(index);
  double top_speed = 0;  // falling
  int top_step = -1, stopped_step = -1;
  double largest_rebound = 0;  // upward speed after the top speed
  for (int step = 0; step < 1500; ++step) {
    StepCarryingItself(chain, &world);
    const MechanismState s = world.ReadMechanism(index);
    if (stopped_step < 0 && -s.qdot > top_speed) {
      top_speed = -s.qdot;
      top_step = step;
    }
    if (top_step >= 0 && stopped_step < 0 && -s.qdot < 0.1 * top_speed) stopped_step = step;
    if (stopped_step >= 0) largest_rebound = std::max(largest_rebound, s.qdot);
  }
  EXPECT_GT(top_speed, 0.2);  // it fell, with the arm
  ASSERT_GE(stopped_step, 0);
  EXPECT_GE(stopped_step - top_step, 3);
  EXPECT_LT(largest_rebound, 0.01 * top_speed);
  EXPECT_NEAR(world.ReadMechanism(index).q, sash.lower - 4.0 * 9.81 / 5e5, 1e-6);
}

TEST(BulletWorldTest, PrismaticJointSlidesAlongItsAxisWithCoulombFriction) {
  // A 2 kg slider on an inclined axis, friction 5 N: gravity along the axis is 2 * 9.81 * sin(45)
  // = 13.87 N, so it accelerates at (13.87 - 5) / 2 = 4.436 m/s^2 down the axis.
  const Eigen::Vector3d axis_W = Eigen::Vector3d(1, 0, 1).normalized();
  BulletWorld world(kGravity, kDt);
  const int index = world.AddMechanism(Slider(axis_W, 2.0, 5.0));
  const Eigen::Vector3d p0 = world.ReadMechanism(index).p_WH;
  for (int step = 0; step < 500; ++step) world.Step();
  const MechanismState s = world.ReadMechanism(index);
  const double expected_q = -0.5 * (2 * 9.81 * std::sqrt(0.5) - 5.0) / 2.0 * 0.5 * 0.5;
  EXPECT_NEAR(s.q, expected_q, 0.01 * std::abs(expected_q));
  EXPECT_LT((s.p_WH - (p0 + s.q * axis_W)).norm(), 1e-9);
  EXPECT_LT((s.tangent_W - axis_W).norm(), 1e-12);
}

TEST(BulletWorldTest, FrictionAboveTheLoadHoldsTheSlider) {
  BulletWorld world(kGravity, kDt);
  const int index = world.AddMechanism(Slider(Eigen::Vector3d::UnitZ(), 2.0, 25.0));  // > 19.6 N
  for (int step = 0; step < 500; ++step) world.Step();
  EXPECT_LT(std::abs(world.ReadMechanism(index).q), 1e-4);
}

TEST(BulletWorldTest, RevoluteHandleMovesAlongTheReportedTangent) {
  // An oven-style door: horizontal hinge along y at z = 0.2; gravity swings it open.
  MechanismSpec door;
  door.name = "oven";
  door.type = MechanismSpec::Type::kRevolute;
  door.p_WA = Eigen::Vector3d(0.6, 0, 0.2);
  door.axis_W = Eigen::Vector3d::UnitY();  // positive rotation tips the top towards +x
  door.p_WH = Eigen::Vector3d(0.6, 0, 0.6);
  door.lower = -0.1;
  door.upper = 1.6;
  door.damping = 0.5;
  door.SetBox(Eigen::Vector3d(0.02, 0.5, 0.45),  // its COM just off balance, 1 mm towards +x
              Eigen::Isometry3d(Eigen::Translation3d(0.601, 0, 0.425)), 3.0);
  BulletWorld tipped(kGravity, kDt);
  const int tipped_index = tipped.AddMechanism(door);
  Eigen::Vector3d previous = tipped.ReadMechanism(tipped_index).p_WH;
  for (int step = 0; step < 2000; ++step) {
    tipped.Step();
    const MechanismState s = tipped.ReadMechanism(tipped_index);
    EXPECT_NEAR((s.p_WH - door.p_WA).norm(), 0.4, 1e-9);
    const Eigen::Vector3d moved = s.p_WH - previous;
    // The tangent points the opening way; after the bounce off the limit the door moves back.
    if (moved.norm() > 1e-6) {
      EXPECT_GT(std::copysign(1.0, s.qdot) * moved.normalized().dot(s.tangent_W), 0.999);
    }
    previous = s.p_WH;
  }
  EXPECT_GT(tipped.ReadMechanism(tipped_index).q, 1.5);  // fell open onto its upper limit
}

TEST(BulletWorldTest, TorsionalSpringWithPreloadSettlesAtItsEquilibrium) {
  // Vertical hinge (gravity does nothing), spring 2 N m/rad with 1 N m preload, limits open below
  // zero: it settles where -(1 + 2 q) = 0, q = -0.5 rad.
  MechanismSpec door;
  door.name = "spring_door";
  door.type = MechanismSpec::Type::kRevolute;
  door.p_WA = Eigen::Vector3d(0.6, 0.3, 0.5);
  door.axis_W = Eigen::Vector3d::UnitZ();
  door.p_WH = Eigen::Vector3d(0.6, 0.0, 0.5);
  door.SetBox(Eigen::Vector3d(0.02, 0.4, 0.5), Eigen::Isometry3d(Eigen::Translation3d(0.61, 0.1, 0.5)), 2.0);
  door.damping = 0.3;
  door.spring_stiffness = 2.0;
  door.spring_preload = 1.0;
  door.lower = -1.5;
  door.upper = 1.5;
  BulletWorld world(kGravity, kDt);
  const int index = world.AddMechanism(door);
  for (int step = 0; step < 8000; ++step) world.Step();
  EXPECT_NEAR(world.ReadMechanism(index).q, -0.5, 1e-3);
}

TEST(BulletWorldTest, ReportsArmContactWithFurniture) {
  const geometry::KinematicChain chain = LoadLwr();
  VectorJ q0 = VectorJ::Zero(7);
  q0[1] = 0.3;  // leaning towards the wall
  // A box wall, and a cylindrical pillar (axis along the piece's z) with the same front face x = 0.45.
  FurnitureSpec wall;
  wall.name = "wall";
  wall.shape.box_size_m = Eigen::Vector3d(0.1, 1, 2);
  wall.X_WF.translation() = Eigen::Vector3d(0.5, 0, 1);
  FurnitureSpec pillar;
  pillar.name = "pillar";
  pillar.shape.kind = geometry::CollisionShape::Kind::kCylinder;
  pillar.shape.radius_m = 0.05;
  pillar.shape.length_m = 2;
  pillar.X_WF.translation() = Eigen::Vector3d(0.5, 0, 1);
  for (const FurnitureSpec& piece : {wall, pillar}) {
    BulletWorld world(kGravity, kDt);
    world.AddArm(chain, Eigen::Isometry3d::Identity(), q0);
    world.AddFurniture(piece);
    for (int step = 0; step < 20; ++step) world.Step();
    EXPECT_TRUE(world.Contacts().empty()) << piece.name;  // the arm starts 0.2 m clear of it
    for (int step = 0; step < 1500; ++step) world.Step();  // uncompensated, it falls onto it
    bool touched = false;
    for (const ContactReport& c : world.Contacts())
      touched |= (c.body_a == "furniture/" + piece.name || c.body_b == "furniture/" + piece.name);
    EXPECT_TRUE(touched) << piece.name;
  }
}

// A door its own loads hold closed sleeps from the start; the arm falling onto it must still
// wake it and push it open (the same lean as above, the panel's front face at x = 0.45).
TEST(BulletWorldTest, ArmFallingOntoAClosedDoorPushesItOpen) {
  const geometry::KinematicChain chain = LoadLwr();
  VectorJ q0 = VectorJ::Zero(7);
  q0[1] = 0.3;
  MechanismSpec door;
  door.name = "door";
  door.type = MechanismSpec::Type::kRevolute;
  door.p_WA = Eigen::Vector3d(0.45, -0.5, 0.5);
  door.axis_W = -Eigen::Vector3d::UnitZ();  // opening swings the panel towards +x, away
  door.p_WH = Eigen::Vector3d(0.45, 0.3, 0.5);
  door.SetBox(Eigen::Vector3d(0.02, 1.0, 1.0),
              Eigen::Isometry3d(Eigen::Translation3d(0.46, 0.0, 0.5)), 2.0);
  door.lower = 0;
  door.upper = 1.5;
  door.target = 1;
  door.time_limit_s = 1;
  BulletWorld world(kGravity, kDt);
  world.AddArm(chain, Eigen::Isometry3d::Identity(), q0);
  const int index = world.AddMechanism(door);
  for (int step = 0; step < 20; ++step) world.Step();
  EXPECT_EQ(world.ReadMechanism(index).q, 0.0);  // untouched, it has not moved at all
  for (int step = 0; step < 1500; ++step) world.Step();
  EXPECT_GT(world.ReadMechanism(index).q, 0.05);
}

// A crank: a balanced 2 kg disc (radius 0.15 m) on a continuous joint about a horizontal axis,
// driven by a constant 0.1 N m (a negative preload) against 0.05 N m s/rad of damping. With
// I = m r^2 / 2 = 0.0225 kg m^2 the angle is q(t) = (tau/c) (t - (I/c)(1 - exp(-c t / I))): it
// turns past 2 pi without a limit or a wrap, and the knob stays on its circle.
TEST(BulletWorldTest, CrankTurnsPastOneTurnOnItsCircle) {
  MechanismSpec crank;
  crank.name = "crank";
  crank.type = MechanismSpec::Type::kContinuous;
  crank.axis_W = Eigen::Vector3d::UnitY();
  crank.p_WA = Eigen::Vector3d(0.6, 0, 0.5);
  crank.p_WH = Eigen::Vector3d(0.6, 0, 0.62);  // knob 0.12 m above the axis
  geometry::CollisionShape disc;
  disc.kind = geometry::CollisionShape::Kind::kCylinder;
  disc.radius_m = 0.15;
  disc.length_m = 0.03;
  crank.shapes = {disc};
  crank.X_WM.translation() = crank.p_WA;
  crank.X_WM.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();  // disc z along -y
  crank.inertial.mass_kg = 2;
  crank.inertial.I_C_L = Eigen::Vector3d(2 * (3 * 0.0225 + 0.0009) / 12, 2 * (3 * 0.0225 + 0.0009) / 12,
                                         0.5 * 2 * 0.0225).asDiagonal();
  crank.damping = 0.05;
  crank.spring_preload = -0.1;  // a constant torque in the opening direction
  crank.lower = -std::numeric_limits<double>::infinity();
  crank.upper = std::numeric_limits<double>::infinity();
  BulletWorld world(kGravity, kDt);
  const int index = world.AddMechanism(crank);
  const double tau = 0.1, c = 0.05, inertia = 0.0225;
  Eigen::Vector3d previous = world.ReadMechanism(index).p_WH;
  for (int step = 1; step <= 5000; ++step) {
    world.Step();
    const MechanismState s = world.ReadMechanism(index);
    // The knob is where rotating the closed knob by q about the axis puts it.
    const Eigen::Vector3d expected_p =
        crank.p_WA + Eigen::AngleAxisd(s.q, crank.axis_W) * (crank.p_WH - crank.p_WA);
    ASSERT_LT((s.p_WH - expected_p).norm(), 1e-9) << "step " << step;
    // The tangent is the direction the knob moves in as q grows.
    const Eigen::Vector3d moved = s.p_WH - previous;
    if (moved.norm() > 1e-6) {
      ASSERT_GT(moved.normalized().dot(s.tangent_W), 0.999) << "step " << step;
    }
    previous = s.p_WH;
  }
  const double t = 5.0;
  const double expected_q = tau / c * (t - inertia / c * (1 - std::exp(-c * t / inertia)));
  const MechanismState end = world.ReadMechanism(index);
  EXPECT_GT(end.q, 2 * M_PI);  // accumulated, not wrapped
  EXPECT_NEAR(end.q, expected_q, 0.005 * expected_q);
  EXPECT_NEAR(end.qdot, tau / c, 0.005 * tau / c);
}

// The simulator puts a link's frame at its centre of mass on the principal axes. A body given with
// a non-diagonal inertia in a frame off its centre must move exactly like the same body given as a
// box in its own (principal) frame: here a tilted box swinging on a horizontal hinge.
TEST(BulletWorldTest, NonDiagonalInertiaMovesLikeTheSameBodyInItsPrincipalFrame) {
  const Eigen::Matrix3d R_WBox = (Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()) *
                                  Eigen::AngleAxisd(-0.4, Eigen::Vector3d::UnitY()) *
                                  Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX())).toRotationMatrix();
  const Eigen::Vector3d p_WBox(0.7, 0.1, 0.3);
  MechanismSpec principal;
  principal.name = "principal";
  principal.type = MechanismSpec::Type::kRevolute;
  principal.axis_W = Eigen::Vector3d(0.2, 1, 0.1).normalized();
  principal.p_WA = Eigen::Vector3d(0.6, 0, 0.6);
  principal.p_WH = Eigen::Vector3d(0.75, 0.1, 0.3);
  Eigen::Isometry3d X_WBox = Eigen::Isometry3d::Identity();
  X_WBox.linear() = R_WBox;
  X_WBox.translation() = p_WBox;
  principal.SetBox(Eigen::Vector3d(0.1, 0.3, 0.05), X_WBox, 2.0);
  principal.lower = -3;
  principal.upper = 3;

  // The same body in a frame M with W's axes at the hinge point: COM off M's origin, inertia full.
  MechanismSpec general = principal;
  general.name = "general";
  general.X_WM = Eigen::Isometry3d(Eigen::Translation3d(principal.p_WA));
  general.inertial.p_LC = p_WBox - principal.p_WA;
  general.inertial.I_C_L = R_WBox * principal.inertial.I_C_L * R_WBox.transpose();
  general.shapes[0].X_LS = general.X_WM.inverse() * X_WBox;
  ASSERT_GT(std::abs(general.inertial.I_C_L(0, 1)), 1e-4);  // really not diagonal

  BulletWorld a(kGravity, kDt), b(kGravity, kDt);
  const int ia = a.AddMechanism(principal), ib = b.AddMechanism(general);
  for (int step = 0; step < 1500; ++step) {
    a.Step();
    b.Step();
  }
  const MechanismState sa = a.ReadMechanism(ia), sb = b.ReadMechanism(ib);
  EXPECT_GT(std::abs(sa.q), 0.2);  // it swung
  EXPECT_NEAR(sa.q, sb.q, 1e-9);
  EXPECT_NEAR(sa.qdot, sb.qdot, 1e-9);
  EXPECT_LT((sa.p_WH - sb.p_WH).norm(), 1e-9);
}

// A 3-joint arm as real robot descriptions give them: <inertial> origins turned and full tensors
// (ixy, ixz, iyz), so no link's inertia is diagonal in its frame. Bullet holds each link on its
// principal axes: the link poses must still be the model's, and from rest a torque must give the
// model's acceleration M(q)^-1 tau (the chain's M uses the full tensors as written).
constexpr char kTurnedInertiaArmUrdf[] = R"(<robot name="turned">
  <link name="base"><inertial><origin xyz="0 0 0.05" rpy="0.2 0 0"/><mass value="4"/>
    <inertia ixx="0.02" ixy="0.003" ixz="0" iyy="0.03" iyz="0.001" izz="0.025"/></inertial>
    <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="100" velocity="3"/></joint>
  <link name="l1"><inertial><origin xyz="0.02 0.01 0.15" rpy="0.4 -0.3 0.7"/><mass value="3"/>
    <inertia ixx="0.05" ixy="0.004" ixz="-0.006" iyy="0.04" iyz="0.002" izz="0.01"/></inertial>
    <collision><origin xyz="0 0 0.15"/><geometry><cylinder radius="0.04" length="0.3"/></geometry></collision></link>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/>
    <origin xyz="0 0 0.3" rpy="0 0.3 0"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="100" velocity="3"/></joint>
  <link name="l2"><inertial><origin xyz="0.12 0 0.02" rpy="-0.5 0.2 0.1"/><mass value="2"/>
    <inertia ixx="0.004" ixy="-0.001" ixz="0.0005" iyy="0.03" iyz="0.0008" izz="0.028"/></inertial>
    <collision><origin xyz="0.12 0 0"/><geometry><box size="0.24 0.05 0.05"/></geometry></collision></link>
  <joint name="j3" type="revolute"><parent link="l2"/><child link="l3"/>
    <origin xyz="0.25 0 0"/><axis xyz="1 0 0"/><limit lower="-3" upper="3" effort="100" velocity="3"/></joint>
  <link name="l3"><inertial><origin xyz="0.04 0.01 -0.01" rpy="1.0 0.5 -0.4"/><mass value="0.8"/>
    <inertia ixx="0.001" ixy="0.0002" ixz="0.0001" iyy="0.002" iyz="-0.0003" izz="0.0025"/></inertial>
    <collision><origin xyz="0.04 0 0"/><geometry><sphere radius="0.03"/></geometry></collision></link>
  <joint name="tool" type="fixed"><parent link="l3"/><child link="tip"/><origin xyz="0.08 0 0"/></joint>
  <link name="tip"/>
</robot>)";

TEST(BulletWorldTest, AnArmWithTurnedFullInertiasMovesAsItsModel) {
  const geometry::KinematicChain chain = geometry::KinematicChain::FromUrdfString(
      kTurnedInertiaArmUrdf, "base", "tip", "turned.urdf");
  for (int k = 0; k <= 3; ++k) {
    const Eigen::Matrix3d& I = chain.links()[static_cast<std::size_t>(k)].inertial.I_C_L;
    ASSERT_GT(std::abs(I(0, 1)) + std::abs(I(0, 2)) + std::abs(I(1, 2)), 1e-4) << k;
  }
  const Eigen::Isometry3d X_WB = SomeBasePose();
  VectorJ q(3);
  q << 0.4, -0.7, 1.1;
  BulletWorld world(Eigen::Vector3d::Zero(), kDt);
  world.AddArm(chain, X_WB, q);
  geometry::KinematicsData data(chain);
  geometry::ForwardKinematics(chain, X_WB, q, &data);
  for (int k = 0; k <= 3; ++k) {
    const Eigen::Isometry3d X = world.ArmLinkPose(k);
    const Eigen::Isometry3d& X_model = data.X_WL[static_cast<std::size_t>(k)];
    EXPECT_LT((X.translation() - X_model.translation()).norm(), 1e-12) << k;
    EXPECT_LT((X.linear() - X_model.linear()).norm(), 1e-12) << k;
  }
  controller::MatrixJ M(3, 3);
  geometry::MassMatrix(chain, data, &M);
  VectorJ tau(3);
  tau << 0.5, -0.3, 0.05;
  const VectorJ qddot = M.ldlt().solve(tau);
  world.SetArmTorques(tau);
  world.Step();
  const VectorJ measured = world.ReadArm().qdot / kDt;
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(measured[i], qddot[i], 1e-6 * qddot.norm()) << i;
}

// A handle shape that overlaps the hand when the scene is built: the grasp must still exempt the
// hand from touching the body it holds (the broadphase pairs overlapping objects on insertion).
TEST(BulletWorldTest, GraspedHandleOverlappingTheHandIsNoContact) {
  const geometry::KinematicChain chain = LoadLwr();
  VectorJ q0(7);
  q0 << 0.0, 0.6, 0.0, 1.2, 0.0, -0.4, 0.0;
  geometry::KinematicsData data(chain);
  geometry::ForwardKinematics(chain, Eigen::Isometry3d::Identity(), q0, &data);
  MechanismSpec slider = Slider(Eigen::Vector3d::UnitY(), 1.0, 0.0);
  slider.p_WH = data.X_WE.translation();
  slider.SetBox(Eigen::Vector3d(0.2, 0.2, 0.2),
                Eigen::Isometry3d(Eigen::Translation3d(slider.p_WH + Eigen::Vector3d(0.15, 0, 0))), 1.0);
  geometry::CollisionShape bar;  // a bar through the grasp point, inside the hand
  bar.kind = geometry::CollisionShape::Kind::kCylinder;
  bar.radius_m = 0.012;
  bar.length_m = 0.15;
  bar.X_LS = slider.X_WM.inverse() * Eigen::Isometry3d(Eigen::Translation3d(slider.p_WH));
  slider.handle_shape = bar;
  for (const bool grasped : {false, true}) {
    BulletWorld world(kGravity, kDt);
    world.AddArm(chain, Eigen::Isometry3d::Identity(), q0);
    const int index = world.AddMechanism(slider);
    if (grasped) world.Grasp(index);
    VectorJ g(7);
    bool touched = false;
    for (int step = 0; step < 5; ++step) {
      geometry::ForwardKinematics(chain, Eigen::Isometry3d::Identity(), world.ReadArm().q, &data);
      geometry::GravityTorques(chain, data, kGravity, &g);
      world.SetArmTorques(g);
      world.Step();
      for (const ContactReport& c : world.Contacts())
        touched |= c.body_a == "mechanism/slider" || c.body_b == "mechanism/slider";
    }
    EXPECT_EQ(touched, !grasped) << (grasped ? "grasped" : "not grasped");
  }
}

// The arm's links collide with each other, the pairs its self-collision filter checks: the
// folding arm (tests/data/folding_arm.urdf) folded by a torque on joint 2 stops where its two
// spheres touch (q2 = 2.636 rad) instead of folding on to the joint limit (3.1 rad).
TEST(BulletWorldTest, TheArmsLinksCollideWithEachOtherAsItsFilterSays) {
  const geometry::KinematicChain chain = geometry::KinematicChain::FromUrdfFile(
      sim::testing::SourcePath("tests/data/folding_arm.urdf"), "l0", "ee");
  VectorJ q0(2);
  q0 << 0, 2.0;
  VectorJ tau(2);
  tau << 0, 2.0;
  const auto fold = [&](bool self_collision) {
    BulletWorld sim(Eigen::Vector3d::Zero(), kDt);
    sim.AddArm(chain, Eigen::Isometry3d::Identity(), q0);
    if (self_collision)
      sim.SetArmSelfCollision(chain, geometry::SelfCollisionFilter::Compute(chain));
    for (int k = 0; k < 1500; ++k) {
      sim.SetArmTorques(tau);
      sim.Step();
    }
    return sim.ReadArm().q[1];
  };
  EXPECT_GT(fold(false), 3.0);
  const double touching = 2 * std::acos(0.25);
  EXPECT_NEAR(fold(true), touching, 0.03);
}

// The folding arm with several shapes of each kind on its two folding links: a box, a sphere and
// a cylinder on the base, a convex hull, a sphere and a box on link 2. Folded by the torque they
// meet, whichever shapes touch first.
const char* const kFoldingArmOfManyShapes = R"(<?xml version="1.0"?>
<robot name="many_shapes">
  <link name="l0">
    <inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
    <collision><geometry><box size="0.08 0.08 0.08"/></geometry></collision>
    <collision><origin xyz="0 0.06 0"/><geometry><sphere radius="0.04"/></geometry></collision>
    <collision><origin xyz="0 -0.06 0"/><geometry><cylinder radius="0.03" length="0.1"/></geometry></collision>
  </link>
  <joint name="j1" type="revolute"><parent link="l0"/><child link="l1"/><axis xyz="0 0 1"/>
    <limit lower="-3.1" upper="3.1" effort="10" velocity="5"/></joint>
  <link name="l1">
    <inertial><origin xyz="0.1 0 0"/><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0.2 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.1" upper="3.1" effort="10" velocity="5"/></joint>
  <link name="l2">
    <inertial><origin xyz="0.2 0 0"/><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <collision><origin xyz="0.2 0 0"/><geometry><mesh filename="tetra.obj"/></geometry></collision>
    <collision><origin xyz="0.2 0.05 0"/><geometry><sphere radius="0.03"/></geometry></collision>
    <collision><origin xyz="0.2 -0.05 0"/><geometry><box size="0.05 0.05 0.05"/></geometry></collision>
  </link>
  <joint name="tip" type="fixed"><parent link="l2"/><child link="ee"/><origin xyz="0.2 0 0"/></joint>
  <link name="ee"/>
</robot>)";

// The steps in which two checked links come near each other, touch and press on take nothing
// from the heap (the control cycle's contract): the folding arm's spheres from 0.22 m apart to
// touching and held together by the torque, then the same with several shapes on each link.
TEST(BulletWorldTest, LinksComingNearAndTouchingAllocateNothing) {
  if (!test_support::CountsAllocations()) GTEST_SKIP() << "allocations are not counted here";
  const auto fold = [](const geometry::KinematicChain& chain, const std::string& tip) {
    VectorJ q0(2);
    q0 << 0, 2.0;
    VectorJ tau(2);
    tau << 0, 2.0;
    BulletWorld sim(Eigen::Vector3d::Zero(), kDt);
    sim.AddArm(chain, Eigen::Isometry3d::Identity(), q0);
    sim.SetArmSelfCollision(chain, geometry::SelfCollisionFilter::Compute(chain));
    sim.SetArmTorques(tau);
    sim.Step();
    long touching_steps = 0;
    test_support::AllocationCounter counter;
    for (int k = 0; k < 1500; ++k) {
      sim.SetArmTorques(tau);
      sim.Step();
      for (const ContactReport& c : sim.Contacts())
        touching_steps += c.body_a == "arm/l0" && c.body_b == tip ? 1 : 0;
    }
    const long allocations = counter.Stop();
    EXPECT_GT(touching_steps, 500);
    EXPECT_LT(sim.ReadArm().q[1], 2.9);  // held by the contact, short of the joint limit
    EXPECT_EQ(allocations, 0);
  };
  {
    SCOPED_TRACE("one sphere a link");
    fold(geometry::KinematicChain::FromUrdfFile(
             sim::testing::SourcePath("tests/data/folding_arm.urdf"), "l0", "ee"),
         "arm/l2");
  }
  {
    SCOPED_TRACE("three shapes a link");
    const auto folder = std::filesystem::temp_directory_path() / "ajar_many_shapes";
    std::filesystem::create_directories(folder);
    std::ofstream(folder / "tetra.obj")
        << "v 0.04 0 -0.04\nv -0.04 0.04 -0.04\nv -0.04 -0.04 -0.04\nv 0 0 0.05\n"
           "f 1 2 3\nf 1 2 4\nf 2 3 4\nf 3 1 4\n";
    const std::string urdf = (folder / "many_shapes.urdf").string();
    std::ofstream(urdf) << kFoldingArmOfManyShapes;
    const geometry::KinematicChain chain = geometry::KinematicChain::FromUrdfFile(urdf, "l0", "ee");
    ASSERT_EQ(chain.links()[2].collisions.size(), 3u);
    fold(chain, "arm/l2");
  }
}

// The test robot (tests/data/iiwa_spheres) with its wrist straight (J6 0): link 5's cover and
// the flange overlap, a pair only the robot's SRDF filters. Filtered, the overlap gets no contact
// and the arm held by its gravity torques moves exactly as with no self-collision at all;
// checked (the filter the robot would have without its SRDF), Bullet pushes on the pair.
TEST(BulletWorldTest, AFilteredPairOverlappingAtRestGetsNoImpulseACheckedOneDoes) {
  const config::WorldSpec world = config::LoadWorldFile(
      sim::testing::SourcePath("tests/data/iiwa_spheres/config/world.yaml"));
  const geometry::KinematicChain chain = robot::LoadRobotChain(world.robot);
  ASSERT_TRUE(world.robot.self_collision);
  const double deg = M_PI / 180;
  VectorJ q0(7);
  q0 << 0, -30 * deg, 0, -90 * deg, 0, 0, 0;
  const int link_5 = 5, link_7 = 7;  // chain links iiwa_link_5, iiwa_link_7
  ASSERT_EQ(chain.links()[link_5].name, "iiwa_link_5");
  ASSERT_EQ(chain.links()[link_7].name, "iiwa_link_7");
  ASSERT_FALSE(world.robot.self_collision->Checked(link_5, link_7));
  const geometry::SelfCollisionFilter without_srdf = geometry::SelfCollisionFilter::Compute(
      chain, {},
      {Eigen::Map<const VectorJ>(world.robot.seed_posture_rad.data(), 7),
       Eigen::Map<const VectorJ>(world.robot.home_rad->data(), 7)});
  ASSERT_TRUE(without_srdf.Checked(link_5, link_7));
  struct Run {
    VectorJ q;
    double wrist_force_N = 0;  // the largest contact force between links 5 and 7
  };
  const auto hold = [&](const geometry::SelfCollisionFilter* filter) {
    BulletWorld sim(kGravity, kDt);
    sim.AddArm(chain, Eigen::Isometry3d::Identity(), q0);
    if (filter != nullptr) sim.SetArmSelfCollision(chain, *filter);
    geometry::KinematicsData data(chain);
    VectorJ g(7);
    Run run;
    for (int k = 0; k < 200; ++k) {
      geometry::ForwardKinematics(chain, Eigen::Isometry3d::Identity(), sim.ReadArm().q, &data);
      geometry::GravityTorques(chain, data, kGravity, &g);
      sim.SetArmTorques(g);
      sim.Step();
      for (const ContactReport& c : sim.Contacts())
        if (c.body_a == "arm/iiwa_link_5" && c.body_b == "arm/iiwa_link_7")
          run.wrist_force_N = std::max(run.wrist_force_N, c.normal_force_N);
    }
    run.q = sim.ReadArm().q;
    return run;
  };
  const Run off = hold(nullptr);
  const Run filtered = hold(world.robot.self_collision.get());
  const Run checked = hold(&without_srdf);
  EXPECT_EQ(filtered.wrist_force_N, 0.0);
  EXPECT_EQ((filtered.q - off.q).cwiseAbs().maxCoeff(), 0.0);
  // Checked, the 7 mm overlap is a contact the solver pushes on as hard as it can: its normal
  // runs through joint 6's axis, so no joint motion separates the two.
  EXPECT_GT(checked.wrist_force_N, 1000.0);
}

}  // namespace
}  // namespace ajar::physics
