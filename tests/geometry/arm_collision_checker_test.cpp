// ArmCollisionChecker on the LWR: its distances agree with CollisionWorld's (a separate FCL path)
// pair by pair, the prefilter (the boxes, and along a segment the motion bound) changes no answer,
// the self pairs are the ones the model allows, and a check allocates nothing.
#include "ajar/geometry/arm_collision_checker.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "allocation_counter.h"
#include "test_shapes.h"

namespace ajar::geometry {
namespace {

using test_support::At;
using test_support::Box;
using test_support::Cylinder;
using test_support::Sphere;

const std::string kLwrPath = std::string(AJAR_SOURCE_DIR) + "/worlds/robots/lwr4.urdf";
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kGjkAgreement_m = 2e-4;

KinematicChain Lwr() { return KinematicChain::FromUrdfFile(kLwrPath, "lwr_base", "lwr_ee"); }

// A few boxes around the arm, as objects "front", "side", "shelf".
CollisionWorld Clutter() {
  CollisionWorld world;
  world.AddShape("front", Box(0.1, 0.6, 0.1), At(0.215, 0, 0.5));  // x face at 0.165
  world.AddShape("side", Box(0.4, 0.05, 1.0), At(0.3, -0.45, 0.5));
  world.AddShape("shelf", Box(0.5, 0.5, 0.03), At(0.5, 0.3, 0.9));
  world.AddShape("shelf", Box(0.03, 0.5, 0.4), At(0.75, 0.3, 0.7));
  return world;
}

VectorJ RandomConfiguration(const KinematicChain& chain, std::mt19937* rng) {
  VectorJ q(chain.num_joints());
  for (int i = 0; i < chain.num_joints(); ++i) {
    const ChainJoint& joint = chain.joints()[static_cast<std::size_t>(i)];
    std::uniform_real_distribution<double> u(joint.lower, joint.upper);
    q(i) = u(*rng);
  }
  return q;
}

// Points on a link shape's surface, in its link's frame: a cylinder's rims, a sphere's poles and
// equator (8 around, 4 heights: 32 points; the LWR's shapes are cylinders and spheres).
std::vector<Eigen::Vector3d> SurfacePoints_L(const CollisionShape& shape) {
  const double radius = shape.radius_m;
  const double half = shape.kind == CollisionShape::Kind::kCylinder ? shape.length_m / 2 : 0.0;
  std::vector<Eigen::Vector3d> points;
  for (int k = 0; k < 8; ++k) {
    const double angle = k * M_PI / 4;
    for (const double z : {-half, half, radius, -radius})
      points.push_back(shape.X_LS *
                       Eigen::Vector3d(radius * std::cos(angle), radius * std::sin(angle), z));
  }
  return points;
}

// The expected distances through CollisionWorld: every arm shape against the world (less one
// object), and every shape pair of the checked link pairs as a one-shape world; clamped at 0.
ArmDistances ExpectedDistances(const KinematicChain& chain, const CollisionWorld& world,
                               const ArmCollisionChecker& checker, const VectorJ& q,
                               int ignored_object) {
  KinematicsData data(chain);
  ForwardKinematics(chain, Eigen::Isometry3d::Identity(), q, &data);
  const std::vector<LinkShape> shapes = ArmCollisionShapes(chain, data);
  ArmDistances expected{kInf, kInf};
  CollisionWorld kept;  // the world without the ignored object
  for (int s = 0; s < world.num_shapes(); ++s) {
    const WorldShape& w = world.shape(s);
    if (w.object_index != ignored_object) kept.AddShape(world.object_name(w.object_index), w.shape, w.X_WS);
  }
  for (const LinkShape& shape : shapes) {
    if (const auto d = kept.SignedDistance(shape.shape, shape.X_WS))
      expected.world_m = std::min(expected.world_m, std::max(d->distance_m, 0.0));
  }
  for (const auto& [i, j] : checker.self_pairs()) {
    for (const LinkShape& a : shapes) {
      if (a.link_index != i) continue;
      for (const LinkShape& b : shapes) {
        if (b.link_index != j) continue;
        CollisionWorld one;
        one.AddShape("b", b.shape, b.X_WS);
        expected.self_m = std::min(expected.self_m, std::max(one.SignedDistance(a.shape, a.X_WS)->distance_m, 0.0));
      }
    }
  }
  return expected;
}

TEST(ArmCollisionCheckerTest, ChecksEveryNonAdjacentLinkPairOfTheLwr) {
  const KinematicChain chain = Lwr();
  const CollisionWorld world;
  const ArmCollisionChecker checker(chain, Eigen::Isometry3d::Identity(), world, 0.01);
  // 8 links (base and 7): 28 pairs, less the 7 adjacent ones; at q = 0 no other pair is within
  // 1 cm (the nearest, link 5's top and link 7's flange, are 7.5 cm apart on the axis).
  ASSERT_EQ(checker.self_pairs().size(), 21u);
  for (const auto& [i, j] : checker.self_pairs()) EXPECT_GE(j, i + 2);
  // A margin larger than that gap leaves the pair (5, 7) out: the model joins them at q = 0.
  const ArmCollisionChecker wide(chain, Eigen::Isometry3d::Identity(), world, 0.08);
  const auto& pairs = wide.self_pairs();
  EXPECT_EQ(std::count(pairs.begin(), pairs.end(), std::make_pair(5, 7)), 0);
  EXPECT_EQ(std::count(pairs.begin(), pairs.end(), std::make_pair(0, 7)), 1);
}

TEST(ArmCollisionCheckerTest, UprightArmIsAHandWorkedDistanceFromABox) {
  const KinematicChain chain = Lwr();
  const CollisionWorld world = Clutter();
  ArmCollisionChecker checker(chain, Eigen::Isometry3d::Identity(), world, 0.01);
  const VectorJ q = VectorJ::Zero(7);  // upright: links 2 and 3 (radius 0.065) span z 0.31-0.71
  const ArmDistances d = checker.Distances(q, {0, 0, -1}, {kInf, kInf});
  EXPECT_NEAR(d.world_m, 0.165 - 0.065, 1e-6);
  EXPECT_TRUE(checker.IsValid(q, {0.099, 0.01, -1}));
  EXPECT_FALSE(checker.IsValid(q, {0.101, 0.01, -1}));
  // Without the front box the nearest is the shelf's near corner edge (x 0.25, y 0.05) at links
  // 4-5's height.
  const int front = *world.FindObject("front");
  const double to_shelf = std::hypot(0.25, 0.05) - 0.065;
  EXPECT_NEAR(checker.Distances(q, {0, 0, front}, {kInf, kInf}).world_m, to_shelf, 1e-6);
  EXPECT_TRUE(checker.IsValid(q, {to_shelf - 0.001, 0.01, front}));
  EXPECT_FALSE(checker.IsValid(q, {to_shelf + 0.001, 0.01, front}));
  // A bound below the true distance caps the answer.
  EXPECT_EQ(checker.Distances(q, {0, 0, -1}, {0.05, 0.02}).world_m, 0.05);
}

TEST(ArmCollisionCheckerTest, DistancesAgreeWithCollisionWorldWithAndWithoutPrefilter) {
  const KinematicChain chain = Lwr();
  const CollisionWorld world = Clutter();
  ArmCollisionChecker fast(chain, Eigen::Isometry3d::Identity(), world, 0.01, true);
  ArmCollisionChecker slow(chain, Eigen::Isometry3d::Identity(), world, 0.01, false);
  std::mt19937 rng(7);
  int invalid = 0, valid = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const VectorJ q = RandomConfiguration(chain, &rng);
    const int ignored = trial % 3 == 0 ? *world.FindObject("shelf") : -1;
    const ArmDistances expected = ExpectedDistances(chain, world, fast, q, ignored);
    const ArmDistances d = fast.Distances(q, {0, 0, ignored}, {kInf, kInf});
    // FCL's two GJKs (the checker's GJKSolver_indep, CollisionWorld's libccd) converge to within
    // 1e-4 m of each other on curved pairs (cylinder against cylinder).
    EXPECT_NEAR(d.world_m, expected.world_m, kGjkAgreement_m) << "trial " << trial;
    EXPECT_NEAR(d.self_m, expected.self_m, kGjkAgreement_m) << "trial " << trial;
    const ArmDistances d_slow = slow.Distances(q, {0, 0, ignored}, {kInf, kInf});
    EXPECT_EQ(d.world_m, d_slow.world_m);
    EXPECT_EQ(d.self_m, d_slow.self_m);
    for (const double margin : {0.0, 0.02, 0.1}) {
      const ClearanceQuery query{margin, margin / 2, ignored};
      const bool expected_valid = expected.world_m > margin && expected.self_m > margin / 2;
      const bool borderline = std::abs(expected.world_m - margin) < kGjkAgreement_m ||
                              std::abs(expected.self_m - margin / 2) < kGjkAgreement_m;
      if (borderline) continue;
      EXPECT_EQ(fast.IsValid(q, query), expected_valid) << "trial " << trial << " margin " << margin;
      EXPECT_EQ(slow.IsValid(q, query), expected_valid) << "trial " << trial << " margin " << margin;
      (expected_valid ? valid : invalid) += 1;
    }
  }
  // The sample has both kinds, self-collisions among them.
  EXPECT_GT(valid, 100);
  EXPECT_GT(invalid, 100);
}

TEST(ArmCollisionCheckerTest, SegmentCheckStopsAtTheFirstStateTooClose) {
  const KinematicChain chain = Lwr();
  const CollisionWorld world = Clutter();
  ArmCollisionChecker checker(chain, Eigen::Isometry3d::Identity(), world, 0.01);
  VectorJ q_a = VectorJ::Zero(7), q_b = VectorJ::Zero(7);
  q_a[1] = -0.5;  // leaning away from the front box (towards -x)
  q_b[1] = 0.5;   // leaning into it
  const ClearanceQuery query{0.02, 0.01, -1};
  const SegmentCheck check = checker.CheckSegment(q_a, q_b, 0.002, query);
  EXPECT_FALSE(check.valid);
  EXPECT_LE(check.min_world_distance_m, 0.02);
  ASSERT_GT(check.states_checked, 1);
  // Every state before the failing one is valid, the failing one is not.
  const int steps = SegmentSteps((q_b - q_a).norm(), 0.002);
  EXPECT_EQ(steps, 500);
  const auto state = [&](int k) { return VectorJ(q_a + (static_cast<double>(k) / steps) * (q_b - q_a)); };
  EXPECT_TRUE(checker.IsValid(state(check.states_checked - 2), query));
  EXPECT_FALSE(checker.IsValid(state(check.states_checked - 1), query));
  // Leaning back is free all the way: every state is checked.
  const SegmentCheck back = checker.CheckSegment(q_a, VectorJ::Zero(7), 0.002, query);
  EXPECT_TRUE(back.valid);
  EXPECT_EQ(back.states_checked, 251);
  EXPECT_NEAR(back.min_world_distance_m, 0.1, 1e-6);  // at q = 0
}

TEST(ArmCollisionCheckerTest, SegmentChecksAreTheSameWithAndWithoutPrefilter) {
  // The motion bound and the boxes skip only pairs that could not change an answer: every result
  // is the one of solving every pair at every state, to the bit.
  const KinematicChain chain = Lwr();
  const CollisionWorld world = Clutter();
  ArmCollisionChecker fast(chain, Eigen::Isometry3d::Identity(), world, 0.01, true);
  ArmCollisionChecker slow(chain, Eigen::Isometry3d::Identity(), world, 0.01, false);
  std::mt19937 rng(11);
  int valid = 0, invalid = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const VectorJ q_a = RandomConfiguration(chain, &rng);
    const VectorJ q_b = q_a + 0.2 * (RandomConfiguration(chain, &rng) - q_a);
    const int ignored = trial % 3 == 0 ? *world.FindObject("front") : -1;
    const ClearanceQuery query{trial % 2 == 0 ? 0.02 : 0.0, 0.01, ignored};
    const SegmentCheck a = fast.CheckSegment(q_a, q_b, 0.002, query);
    const SegmentCheck b = slow.CheckSegment(q_a, q_b, 0.002, query);
    EXPECT_EQ(a.valid, b.valid) << "trial " << trial;
    EXPECT_EQ(a.states_checked, b.states_checked) << "trial " << trial;
    EXPECT_EQ(a.min_world_distance_m, b.min_world_distance_m) << "trial " << trial;
    (a.valid ? valid : invalid) += 1;
  }
  EXPECT_GT(valid, 5);
  EXPECT_GT(invalid, 5);
}

// A checker that takes its arm (shapes, self pairs) from another, built elsewhere in an empty
// world, answers as one built from scratch at its base in its world, to the bit.
TEST(ArmCollisionCheckerTest, AnArmTakenFromAnotherCheckerAnswersAsOneBuiltThere) {
  const KinematicChain chain = Lwr();
  const CollisionWorld empty;
  const CollisionWorld world = Clutter();
  const ArmCollisionChecker elsewhere(chain, Eigen::Isometry3d::Identity(), empty, 0.08);
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.translation() = Eigen::Vector3d(0.05, -0.03, 0.02);
  X_WB.rotate(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ()));
  ArmCollisionChecker own(chain, X_WB, world, 0.08);
  ArmCollisionChecker taken(elsewhere, X_WB, world);
  EXPECT_EQ(taken.self_pairs(), own.self_pairs());
  EXPECT_LT(own.self_pairs().size(), 21u);  // the wide margin left a pair out: it must carry over
  const int front = *world.FindObject("front");
  own.CheckObjectFromLink(front, 3);
  taken.CheckObjectFromLink(front, 3);
  std::mt19937 rng(5);
  int invalid = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const VectorJ q_a = RandomConfiguration(chain, &rng);
    const VectorJ q_b = q_a + 0.2 * (RandomConfiguration(chain, &rng) - q_a);
    const ClearanceQuery query{0.02, 0.01, -1};
    EXPECT_EQ(taken.IsValid(q_a, query), own.IsValid(q_a, query)) << "trial " << trial;
    const SegmentCheck a = taken.CheckSegment(q_a, q_b, 0.002, query);
    const SegmentCheck b = own.CheckSegment(q_a, q_b, 0.002, query);
    EXPECT_EQ(a.valid, b.valid) << "trial " << trial;
    EXPECT_EQ(a.states_checked, b.states_checked) << "trial " << trial;
    EXPECT_EQ(a.min_world_distance_m, b.min_world_distance_m) << "trial " << trial;
    invalid += a.valid ? 0 : 1;
  }
  EXPECT_GT(invalid, 3);
}

// CheckSegment's answer is the single walk's of its definition: the states in order, each
// world pair solved unless its boxes are at least the running minimum away (Distances with that
// minimum as the bound). Also where the nearest pair's boxes' gap is its shapes' (the shoulder
// cylinder, upright, turning about its own axis before a door's face), so that its distances at
// the states tie to rounding.
TEST(ArmCollisionCheckerTest, SegmentCheckIsTheSingleWalksAnswer) {
  const KinematicChain chain = Lwr();
  const CollisionWorld clutter = Clutter();
  CollisionWorld door;
  door.AddShape("door", Box(0.02, 0.5, 0.6), At(0.82, 0.2, 0.55));  // x face at 0.81
  ArmCollisionChecker cluttered(chain, Eigen::Isometry3d::Identity(), clutter, 0.01);
  ArmCollisionChecker before_door(chain, Eigen::Isometry3d::Identity(), door, 0.01);
  std::mt19937 rng(5);
  for (int trial = 0; trial < 24; ++trial) {
    const bool tie = trial % 2 == 0;
    ArmCollisionChecker& checker = tie ? before_door : cluttered;
    VectorJ q_a = RandomConfiguration(chain, &rng);
    VectorJ q_b = q_a + 0.2 * (RandomConfiguration(chain, &rng) - q_a);
    if (tie) {  // leaning back, turning about the base's axis only: the shoulder is nearest
      q_a << 0.05 * trial, -1.0, 0, 0, 0, 0, 0;
      q_b = q_a;
      q_b[0] -= 0.3;
    }
    const ClearanceQuery query{0.02, 0.01, -1};
    const int steps = SegmentSteps((q_b - q_a).norm(), 0.002);
    double running = kInf;
    int states = 0;
    bool valid = true;
    for (int k = 0; k <= steps && valid; ++k) {
      const VectorJ q = q_a + (static_cast<double>(k) / steps) * (q_b - q_a);
      ++states;
      running = checker.Distances(q, query, {running, kInf}).world_m;
      valid = running > query.world_clearance_m && checker.IsValid(q, {0, 0.01, -1});
    }
    if (tie) {
      EXPECT_NEAR(running, 0.81 - 0.065, 1e-9);
    }
    const SegmentCheck check = checker.CheckSegment(q_a, q_b, 0.002, query);
    EXPECT_EQ(check.valid, valid) << "trial " << trial;
    EXPECT_EQ(check.states_checked, states) << "trial " << trial;
    EXPECT_EQ(check.min_world_distance_m, running) << "trial " << trial;
  }
}

// base -> j0 (revolute, z) -> l1 -> j1 (prismatic, x, 0.4 m out, -0.1 .. 0.3 m) -> l2
// -> j2 (revolute, y, 0.25 m up) -> l3.
constexpr char kMixedArm[] = R"(<robot name="mixed">
  <link name="base"/>
  <joint name="j0" type="revolute">
    <parent link="base"/><child link="l1"/>
    <origin xyz="0 0 0.5" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="10" velocity="1"/>
  </joint>
  <link name="l1"/>
  <joint name="j1" type="prismatic">
    <parent link="l1"/><child link="l2"/>
    <origin xyz="0.4 0 0" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-0.1" upper="0.3" effort="10" velocity="1"/>
  </joint>
  <link name="l2"/>
  <joint name="j2" type="revolute">
    <parent link="l2"/><child link="l3"/>
    <origin xyz="0 0 0.25" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="10" velocity="1"/>
  </joint>
  <link name="l3"/>
</robot>)";

TEST(ShapeMotionLeversTest, BoundingRadiiAreHandWorked) {
  EXPECT_DOUBLE_EQ(BoundingRadius(Box(2, 3, 6)), 3.5);        // sqrt(1 + 2.25 + 9)
  EXPECT_DOUBLE_EQ(BoundingRadius(Cylinder(0.3, 0.8)), 0.5);  // hypot(0.3, 0.4)
  EXPECT_DOUBLE_EQ(BoundingRadius(Sphere(0.07)), 0.07);
}

TEST(ShapeMotionLeversTest, LeversAreHandWorkedOnAMixedChain) {
  const KinematicChain chain =
      KinematicChain::FromUrdfString(kMixedArm, "base", "l3", "mixed.urdf");
  CollisionShape box = Box(0.2, 0.2, 0.2);
  box.X_LS = At(0.3, 0, 0.4);  // 0.5 m from the link origin
  const double r = std::sqrt(0.12) / 2;
  // On l3: j2 swings it about l3's origin (0.5 + r); j1 slides it (1); j0 swings it about an
  // axis 0.25 m below l3's origin and 0.4 m plus up to 0.3 m of slide in from there.
  const VectorJ on_l3 = ShapeMotionLevers(chain, 3, box);
  ASSERT_EQ(on_l3.size(), 3);
  EXPECT_DOUBLE_EQ(on_l3[2], 0.5 + r);
  EXPECT_DOUBLE_EQ(on_l3[1], 1.0);
  EXPECT_DOUBLE_EQ(on_l3[0], 0.5 + r + 0.25 + 0.3 + 0.4);
  // On l1 only j0 moves it; on the base nothing does.
  const VectorJ on_l1 = ShapeMotionLevers(chain, 1, box);
  EXPECT_DOUBLE_EQ(on_l1[0], 0.5 + r);
  EXPECT_EQ(on_l1[1], 0.0);
  EXPECT_EQ(on_l1[2], 0.0);
  EXPECT_TRUE(ShapeMotionLevers(chain, 0, box).isZero());
  EXPECT_THROW(ShapeMotionLevers(chain, 4, box), std::invalid_argument);
}

TEST(ShapeMotionLeversTest, NoPointOfAnLwrShapeMovesFartherThanItsLevers) {
  // Points on every link shape's surface, moved between random configurations: the distance each
  // travels never exceeds sum_j levers_j |dq_j| (the chord is no longer than the path).
  const KinematicChain chain = Lwr();
  KinematicsData a(chain), b(chain);
  std::mt19937 rng(3);
  int checked = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const VectorJ q_a = RandomConfiguration(chain, &rng);
    const VectorJ q_b =
        q_a + (trial % 2 == 0 ? 0.01 : 1.0) * (RandomConfiguration(chain, &rng) - q_a);
    ForwardKinematics(chain, Eigen::Isometry3d::Identity(), q_a, &a);
    ForwardKinematics(chain, Eigen::Isometry3d::Identity(), q_b, &b);
    for (int link = 0; link <= chain.num_joints(); ++link) {
      for (const CollisionShape& shape : chain.links()[static_cast<std::size_t>(link)].collisions) {
        const double bound_m = ShapeMotionLevers(chain, link, shape).dot((q_b - q_a).cwiseAbs());
        const auto l = static_cast<std::size_t>(link);
        for (const Eigen::Vector3d& p_L : SurfacePoints_L(shape)) {
          const double moved_m = (b.X_WL[l] * p_L - a.X_WL[l] * p_L).norm();
          EXPECT_LE(moved_m, bound_m + 1e-12) << "trial " << trial << " link " << link;
          ++checked;
        }
      }
    }
  }
  EXPECT_GT(checked, 10000);
}

TEST(ShapeMotionLeversTest, SegmentLeversAreHandWorkedOnAMixedChain) {
  const KinematicChain chain =
      KinematicChain::FromUrdfString(kMixedArm, "base", "l3", "mixed.urdf");
  CollisionShape box = Box(0.2, 0.2, 0.2);
  box.X_LS = At(0.3, 0, 0.4);
  const double r = std::sqrt(0.12) / 2;
  KinematicsData at_zero(chain);
  ForwardKinematics(chain, Eigen::Isometry3d::Identity(), VectorJ::Zero(3), &at_zero);
  const VectorJ levers = ShapeMotionLevers(chain, 3, box);
  VectorJ dq_abs(3);
  dq_abs << 0.1, 0.05, 0.2;
  const VectorJ on_l3 =
      SegmentMotionLevers(chain, at_zero, 3, box.X_LS.translation(), r, levers, dq_abs);
  // At q = 0 the box's centre is at (0.7, 0, 1.15). j2's axis (y, through (0.4, 0, 0.75)) is
  // |(0.3, 0, 0.4)| = 0.5 from it: the stretched-out lever already. j1 slides (1). j0's axis (z,
  // through (0, 0, 0.5)) is 0.7 from it, and j2 and j1 can carry it (0.5 + r) * 0.2 + 0.05
  // further out over the segment: 0.7 + r + 0.1 + 0.2 r + 0.05, against 1.45 + r stretched out.
  EXPECT_DOUBLE_EQ(on_l3[2], 0.5 + r);
  EXPECT_EQ(on_l3[1], 1.0);
  EXPECT_NEAR(on_l3[0], 0.85 + 1.2 * r, 1e-15);
  EXPECT_LT(on_l3[0], levers[0]);
  // A segment so long that the bound passes the stretched-out lever keeps the lever.
  const VectorJ long_way = SegmentMotionLevers(chain, at_zero, 3, box.X_LS.translation(), r,
                                               levers, VectorJ::Constant(3, 3.0));
  EXPECT_EQ(long_way[0], levers[0]);
}

TEST(ShapeMotionLeversTest, NoPointOfAnLwrShapeMovesFartherThanItsSegmentLevers) {
  // Along random segments (short and long), between consecutive states of 64 each, no point of
  // a link shape moves farther than the segment levers found at the segment's start allow.
  const KinematicChain chain = Lwr();
  KinematicsData at_a(chain), now(chain), before(chain);
  std::mt19937 rng(5);
  constexpr int kStates = 64;
  int checked = 0, tighter = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const VectorJ q_a = RandomConfiguration(chain, &rng);
    const VectorJ q_b =
        q_a + (trial % 2 == 0 ? 0.1 : 1.0) * (RandomConfiguration(chain, &rng) - q_a);
    const VectorJ dq_abs = (q_b - q_a).cwiseAbs();
    ForwardKinematics(chain, Eigen::Isometry3d::Identity(), q_a, &at_a);
    for (int link = 0; link <= chain.num_joints(); ++link) {
      for (const CollisionShape& shape : chain.links()[static_cast<std::size_t>(link)].collisions) {
        const VectorJ levers = ShapeMotionLevers(chain, link, shape);
        const VectorJ segment = SegmentMotionLevers(
            chain, at_a, link, shape.X_LS.translation(), BoundingRadius(shape), levers, dq_abs);
        ASSERT_TRUE((segment.array() <= levers.array()).all()) << "link " << link;
        if (segment.dot(dq_abs) < levers.dot(dq_abs)) ++tighter;
        const double bound_m = segment.dot(dq_abs) / kStates;
        const std::vector<Eigen::Vector3d> points_L = SurfacePoints_L(shape);
        const auto l = static_cast<std::size_t>(link);
        ForwardKinematics(chain, Eigen::Isometry3d::Identity(), q_a, &before);
        for (int k = 1; k <= kStates; ++k) {
          const VectorJ q = SegmentState(q_a, q_b, k, kStates);
          ForwardKinematics(chain, Eigen::Isometry3d::Identity(), q, &now);
          for (const Eigen::Vector3d& p_L : points_L) {
            const double moved_m = (now.X_WL[l] * p_L - before.X_WL[l] * p_L).norm();
            EXPECT_LE(moved_m, bound_m + 1e-12) << "trial " << trial << " link " << link;
            ++checked;
          }
          std::swap(now, before);
        }
      }
    }
  }
  EXPECT_GT(checked, 100000);
  EXPECT_GT(tighter, 100);  // the point of it: most segments' bounds are below the levers'
}

TEST(ShapeMotionLeversTest, TheHandMovesNoFartherThanItsSegmentLevers) {
  // The grasp line's bound (approach_planner.cpp): the hand's point E, a ball of radius 0 on the
  // last link, between consecutive states of random segments.
  const KinematicChain chain = Lwr();
  const int n = chain.num_joints();
  const Eigen::Vector3d p_LE = chain.X_LE().translation();
  const VectorJ levers = BallMotionLevers(chain, n, p_LE, 0);
  KinematicsData at_a(chain), now(chain);
  std::mt19937 rng(7);
  constexpr int kStates = 100;
  for (int trial = 0; trial < 100; ++trial) {
    const VectorJ q_a = RandomConfiguration(chain, &rng);
    const VectorJ q_b = q_a + 0.2 * (RandomConfiguration(chain, &rng) - q_a);
    const VectorJ dq_abs = (q_b - q_a).cwiseAbs();
    ForwardKinematics(chain, Eigen::Isometry3d::Identity(), q_a, &at_a);
    const double step_m =
        SegmentMotionLevers(chain, at_a, n, p_LE, 0, levers, dq_abs).dot(dq_abs) / kStates;
    EXPECT_LE(step_m, levers.dot(dq_abs) / kStates);
    Eigen::Vector3d before = at_a.X_WE.translation();
    for (int k = 1; k <= kStates; ++k) {
      ForwardKinematics(chain, Eigen::Isometry3d::Identity(), SegmentState(q_a, q_b, k, kStates),
                        &now);
      EXPECT_LE((now.X_WE.translation() - before).norm(), step_m + 1e-12) << "trial " << trial;
      before = now.X_WE.translation();
    }
  }
}

TEST(ArmCollisionCheckerTest, ChecksAllocateNothing) {
  const KinematicChain chain = Lwr();
  const CollisionWorld world = Clutter();
  ArmCollisionChecker checker(chain, Eigen::Isometry3d::Identity(), world, 0.01);
  VectorJ q(7);
  q << 0.3, 0.8, -0.4, 1.1, 0.5, -0.6, 0.2;
  checker.IsValid(q, {0.02, 0.01, -1});
  test_support::AllocationCounter counter;
  checker.IsValid(q, {0.02, 0.01, -1});
  checker.Distances(q, {0.02, 0.01, -1}, {kInf, kInf});
  checker.CheckSegment(q, VectorJ::Zero(7), 0.002, {0.02, 0.01, -1});
  EXPECT_EQ(counter.Stop(), 0);
}

TEST(ArmCollisionCheckerTest, RejectsBadMargins) {
  const KinematicChain chain = Lwr();
  const CollisionWorld world;
  EXPECT_THROW(ArmCollisionChecker(chain, Eigen::Isometry3d::Identity(), world, -0.01),
               std::invalid_argument);
  ArmCollisionChecker checker(chain, Eigen::Isometry3d::Identity(), world, 0.01);
  EXPECT_THROW(checker.CheckSegment(VectorJ::Zero(7), VectorJ::Zero(7), 0, {}), std::invalid_argument);
}

}  // namespace
}  // namespace ajar::geometry
