// ArmCollisionChecker on the LWR: its distances agree with CollisionWorld's (a separate FCL path)
// pair by pair, the prefilter changes no answer, the self pairs are the ones the model allows, and
// a check allocates nothing.
#include "ajar/geometry/arm_collision_checker.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "allocation_counter.h"
#include "test_shapes.h"

namespace ajar::geometry {
namespace {

using test_support::At;
using test_support::Box;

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
