// Base placement and the base's path (base_placement.h) on ur5_mobile.urdf: the moving body's
// clearance against hand-worked distances, candidates where their definition puts them, the
// search's choice and its stopping rules with a made-up arm check, the reach bound, straight and
// planned paths that keep their clearance, and determinism. Also the two pieces the mobile
// approach added to the arm's checks (CollisionWorld::Clone and CheckObjectFromLink), and the
// platform's distances to the map that the base's obstacle field uses (PlatformClearance).
#include "ajar/geometry/base_placement.h"

#include <gtest/gtest.h>

#include "config_problem.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "ajar/geometry/arm_collision_checker.h"
#include "ajar/geometry/platform_clearance.h"
#include "test_shapes.h"

namespace ajar::geometry {
namespace {

using test_support::kValid;
using test_support::Problem;

using test_support::At;
using test_support::Box;

const std::string kUr5Path = std::string(AJAR_SOURCE_DIR) + "/worlds/robots/ur5_mobile.urdf";
constexpr double kDeg = M_PI / 180.0;

KinematicChain Ur5() { return KinematicChain::FromUrdfFile(kUr5Path, "base_link", "grasp_point"); }
PlatformModel Platform() { return ReadPlatform(kUr5Path, "mobile_base", "base_link"); }
// worlds/mobile.yaml's home: the arm tucked above the platform's front.
VectorJ Home() {
  VectorJ q(6);
  q << 0, -130 * kDeg, 130 * kDeg, -90 * kDeg, 90 * kDeg, 0;
  return q;
}

TEST(MovingBaseCheckerTest, ClearanceBehindThePlatformIsTheGapToItsBackFace) {
  const KinematicChain chain = Ur5();
  const PlatformModel platform = Platform();
  CollisionWorld world;
  // A wall behind the platform (the arm is tucked in front): its face at x = -0.5, the
  // platform's back face (a 0.6 m long box centred on P) at x = -0.3.
  world.AddShape("wall", Box(0.1, 2.0, 1.0), At(-0.55, 0, 0.5));
  const MovingBaseChecker checker(chain, platform, Home(), world);
  EXPECT_NEAR(checker.Clearance(Eigen::Vector3d::Zero()), 0.2, 1e-6);
  EXPECT_TRUE(checker.IsValid(Eigen::Vector3d::Zero(), 0.19));
  EXPECT_FALSE(checker.IsValid(Eigen::Vector3d::Zero(), 0.21));
  // Moved 0.15 m back: 5 cm left.
  EXPECT_NEAR(checker.Clearance(Eigen::Vector3d(-0.15, 0, 0)), 0.05, 1e-6);
  // Turned by 90 deg the platform's side (0.25 m from P) faces the wall.
  EXPECT_NEAR(checker.Clearance(Eigen::Vector3d(0, 0, M_PI / 2)), 0.25, 1e-6);
  // The corner of the platform is 0.39 m from P's axis; the tucked arm reaches farther forward.
  EXPECT_GE(checker.sweep_radius_m(), std::hypot(0.3, 0.25));
  EXPECT_EQ(checker.shapes_P().size(), platform.shapes.size() + ArmCollisionShapes(
      chain, [&] { KinematicsData d(chain); ForwardKinematics(chain, platform.X_PA, Home(), &d);
                   return d; }()).size());
}

TEST(MovingBaseCheckerTest, TheCarriedArmCounts) {
  const KinematicChain chain = Ur5();
  const PlatformModel platform = Platform();
  CollisionWorld world;
  // A bar across, 1 m up, through where the tucked hand is (0.36 m ahead of P): far above the
  // platform (0.38 m high), not clear of the arm.
  world.AddShape("bar", Box(0.05, 2.0, 0.05), At(0.36, 0, 1.0));
  const MovingBaseChecker checker(chain, platform, Home(), world);
  EXPECT_FALSE(checker.IsValid(Eigen::Vector3d::Zero(), 0.01));
  EXPECT_THROW(MovingBaseChecker(chain, platform, VectorJ::Zero(3), world), std::invalid_argument);
}

BasePlacementOptions Options() {
  BasePlacementOptions o;
  o.reach_m = {0.6, 0.7};
  o.bearing_rad = {0, 30 * kDeg};
  o.num_azimuths = 12;
  o.clearance_m = 0.05;
  o.travel_weight_per_m = 0.1;
  o.max_evaluations = 100;
  o.enough_reachable = 100;
  return o;
}

TEST(BasePlacementTest, CandidatesStandWhereTheirDefinitionPutsThem) {
  const KinematicChain chain = Ur5();
  const PlatformModel platform = Platform();
  CollisionWorld world;
  world.AddShape("cupboard", Box(0.4, 1.0, 1.0), At(1.2, 0, 0.5));  // front face at x = 1.0
  const MovingBaseChecker checker(chain, platform, Home(), world);
  const Eigen::Vector3d p_WH(0.95, 0, 0.8);
  const Eigen::Vector3d start(-1, 0, 0);
  const std::vector<BaseCandidate> candidates =
      BasePlacementCandidates(checker, platform.X_PA, p_WH, start, Options());
  ASSERT_FALSE(candidates.empty());
  // 2 x 2 x 12 generated; those in or near the cupboard are gone.
  EXPECT_LT(candidates.size(), 48u);
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    const BaseCandidate& c = candidates[k];
    EXPECT_TRUE(checker.IsValid(c.pose_W, 0.05));
    const Eigen::Isometry3d X_WA = PlatformPoseFromPlanar(c.pose_W) * platform.X_PA;
    const Eigen::Vector3d p_AH = X_WA.inverse() * p_WH;
    const double reach = p_AH.head<2>().norm();
    EXPECT_TRUE(std::abs(reach - 0.6) < 1e-9 || std::abs(reach - 0.7) < 1e-9) << reach;
    const double bearing = std::atan2(p_AH.y(), p_AH.x());
    EXPECT_TRUE(std::abs(bearing) < 1e-9 || std::abs(bearing - 30 * kDeg) < 1e-9) << bearing;
    const double travel = (c.pose_W.head<2>() - start.head<2>()).norm() +
                          checker.sweep_radius_m() * std::abs(WrapAngle(c.pose_W.z() - start.z()));
    EXPECT_NEAR(c.travel_m, travel, 1e-12);
    if (k > 0) {
      EXPECT_LE(candidates[k - 1].travel_m, c.travel_m);
    }
    EXPECT_LT(c.pose_W.x(), 1.0);  // in front of the cupboard, none behind or in it
  }
}

TEST(BasePlacementTest, TheBestScoreWinsAndTheSearchStopsWhenNothingCanBeatIt) {
  const KinematicChain chain = Ur5();
  const PlatformModel platform = Platform();
  CollisionWorld world;
  const MovingBaseChecker checker(chain, platform, Home(), world);
  const Eigen::Vector3d p_WH(1, 0, 0.8), start(0, 0, 0);
  const std::vector<BaseCandidate> all =
      BasePlacementCandidates(checker, platform.X_PA, p_WH, start, Options());
  ASSERT_EQ(all.size(), 48u);  // nothing in the way
  // A made-up arm: reachable only with the handle straight ahead, margin 0.5 at 0.6 m and 0.9 at
  // 0.7 m.
  int calls = 0;
  const ReachCheck reach = [&](const Eigen::Vector3d& pose_W) -> std::optional<double> {
    ++calls;
    const Eigen::Vector3d p_AH = (PlatformPoseFromPlanar(pose_W) * platform.X_PA).inverse() * p_WH;
    if (std::abs(p_AH.y()) > 1e-9) return std::nullopt;
    return p_AH.head<2>().norm() < 0.65 ? 0.5 : 0.9;
  };
  BasePlacementOptions options = Options();
  const std::vector<BaseCandidate> placed =
      PlaceBase(checker, platform.X_PA, p_WH, start, options, reach);
  ASSERT_FALSE(placed.empty());
  const BaseCandidate& best = placed.front();
  EXPECT_EQ(best.limit_margin, 0.9);
  EXPECT_NEAR(best.score, 0.9 - 0.1 * best.travel_m, 1e-12);
  for (const BaseCandidate& c : placed) EXPECT_LE(c.score, best.score);
  // The best straight-ahead 0.7 m candidate is the one facing the handle from the start's side:
  // the platform at x = 1 - 0.7 - 0.15 (the arm's mount), no turn.
  EXPECT_NEAR(best.pose_W.x(), 1 - 0.7 - platform.X_PA.translation().x(), 1e-9);
  EXPECT_NEAR(best.pose_W.y(), 0, 1e-9);
  EXPECT_NEAR(best.pose_W.z(), 0, 1e-9);
  // Branch and bound: once the travel alone costs more than 1 - best score, nothing is checked.
  EXPECT_LT(calls, static_cast<int>(all.size()));
  const double bound_travel = (1 - best.score) / options.travel_weight_per_m;
  int needed = 0;
  for (const BaseCandidate& c : all) needed += c.travel_m < bound_travel ? 1 : 0;
  EXPECT_LE(calls, needed);

  // Stopping after the first reachable one, and after one check.
  options.enough_reachable = 1;
  calls = 0;
  EXPECT_EQ(PlaceBase(checker, platform.X_PA, p_WH, start, options, reach).size(), 1u);
  options.max_evaluations = 1;
  calls = 0;
  EXPECT_LE(PlaceBase(checker, platform.X_PA, p_WH, start, options, reach).size(), 1u);
  EXPECT_EQ(calls, 1);
  // Nothing reachable: empty.
  options = Options();
  EXPECT_TRUE(PlaceBase(checker, platform.X_PA, p_WH, start, options,
                        [](const Eigen::Vector3d&) { return std::optional<double>(); })
                  .empty());
}

TEST(BasePlacementTest, BadOptionsAreNamed) {
  BasePlacementOptions o = Options();
  EXPECT_EQ(o.Validate(), kValid);
  o.num_azimuths = 0;
  EXPECT_EQ(o.Validate(), Problem("num_azimuths", "0", "an integer >= 1"));
  o = Options();
  o.reach_m = {0.6, -1};
  EXPECT_EQ(o.Validate(), Problem("reach_m[1]", "-1", "a finite value > 0"));
  o = Options();
  o.enough_reachable = 0;
  EXPECT_EQ(o.Validate(), Problem("enough_reachable", "0", "an integer >= 1"));
  const KinematicChain chain = Ur5();
  const PlatformModel platform = Platform();
  CollisionWorld world;
  const MovingBaseChecker checker(chain, platform, Home(), world);
  EXPECT_THROW(BasePlacementCandidates(checker, platform.X_PA, Eigen::Vector3d::Zero(),
                                       Eigen::Vector3d::Zero(), o),
               ConfigError);
}

TEST(ArmReachBoundTest, NoConfigurationReachesFartherAndStretchedOutComesClose) {
  const KinematicChain chain = Ur5();
  const double bound = ArmReachBound(chain);
  std::mt19937 rng(3);
  KinematicsData data(chain);
  double farthest = 0;
  for (int k = 0; k < 2000; ++k) {
    VectorJ q(chain.num_joints());
    for (int i = 0; i < chain.num_joints(); ++i) {
      const ChainJoint& joint = chain.joints()[static_cast<std::size_t>(i)];
      q[i] = std::uniform_real_distribution<double>(joint.lower, joint.upper)(rng);
    }
    ForwardKinematics(chain, Eigen::Isometry3d::Identity(), q, &data);
    const double d =
        (data.X_WE.translation() - chain.joints().front().X_PJ.translation()).norm();
    EXPECT_LE(d, bound);
    farthest = std::max(farthest, d);
  }
  // Random configurations come within 30 % of it (a UR5 reaches 0.85 m from its shoulder, plus
  // the wrist and hand offsets the bound adds up straight): a bound, not a guess far off.
  EXPECT_GT(farthest, 0.7 * bound);
}

BasePathOptions PathOptions() {
  BasePathOptions o;
  o.clearance_m = 0.05;
  o.resolution_m = 0.01;
  o.margin_m = 1.0;
  o.planning_iterations = 100000;
  o.planning_time_s = 2.0;
  o.max_simplify_rounds = 10;
  o.seed = 4;
  return o;
}

TEST(BasePathTest, FreeFloorGivesTheStraightSegmentAndTheShorterTurn) {
  const KinematicChain chain = Ur5();
  const PlatformModel platform = Platform();
  CollisionWorld world;
  world.AddShape("far", Box(0.1, 0.1, 0.1), At(10, 10, 0.05));
  const MovingBaseChecker checker(chain, platform, Home(), world);
  // From yaw 170 deg to -170 deg: 20 deg through 180, not 340 back.
  const BasePath path = PlanBasePath(checker, Eigen::Vector3d(0, 0, 170 * kDeg),
                                     Eigen::Vector3d(1, 0.5, -170 * kDeg), PathOptions());
  ASSERT_TRUE(path.found) << path.detail;
  EXPECT_TRUE(path.straight);
  ASSERT_EQ(path.waypoints_W.size(), 2u);
  EXPECT_NEAR(path.waypoints_W.back().z(), 190 * kDeg, 1e-12);
  EXPECT_GT(path.clearance_m, 10);
}

// A wall between start and goal with a gap at one end: the base must go round.
CollisionWorld WallWithGap() {
  CollisionWorld world;
  world.AddShape("wall", Box(0.1, 3.0, 1.0), At(1.0, 1.2, 0.5));  // y from -0.3 to 2.7
  return world;
}

TEST(BasePathTest, AWallInTheWayGetsAPathRoundItThatKeepsTheClearance) {
  const KinematicChain chain = Ur5();
  const PlatformModel platform = Platform();
  const CollisionWorld world = WallWithGap();
  const MovingBaseChecker checker(chain, platform, Home(), world);
  const Eigen::Vector3d start(0, 0, 0), goal(2, 0, M_PI);
  const BasePath path = PlanBasePath(checker, start, goal, PathOptions());
  ASSERT_TRUE(path.found) << path.detail;
  EXPECT_FALSE(path.straight);
  ASSERT_GE(path.waypoints_W.size(), 3u);
  EXPECT_EQ(path.waypoints_W.front(), start);
  EXPECT_NEAR(path.waypoints_W.back().x(), 2, 1e-9);
  EXPECT_NEAR(std::cos(path.waypoints_W.back().z()), -1, 1e-9);
  EXPECT_GE(path.clearance_m, 0.05);
  // Every state between the waypoints, 1 cm apart (a turn counted at the sweep radius), keeps
  // the clearance: what the base will drive through.
  const double r = checker.sweep_radius_m();
  for (std::size_t k = 0; k + 1 < path.waypoints_W.size(); ++k) {
    const Eigen::Vector3d& a = path.waypoints_W[k];
    const Eigen::Vector3d& b = path.waypoints_W[k + 1];
    const double length = (b - a).head<2>().norm() + r * std::abs(b.z() - a.z());
    const int steps = static_cast<int>(std::ceil(length / 0.005)) + 1;
    for (int s = 0; s <= steps; ++s) {
      const Eigen::Vector3d pose = a + (static_cast<double>(s) / steps) * (b - a);
      EXPECT_TRUE(checker.IsValid(pose, 0.04)) << "segment " << k << " at " << pose.transpose();
    }
  }
  // Same seed, same path; it goes below the wall's end at y = -0.3.
  const BasePath again = PlanBasePath(checker, start, goal, PathOptions());
  EXPECT_EQ(again.waypoints_W, path.waypoints_W);
  double lowest_y = 0;
  for (const Eigen::Vector3d& p : path.waypoints_W) lowest_y = std::min(lowest_y, p.y());
  EXPECT_LT(lowest_y, -0.3);
}

// The path's clearance skips the states a bound says cannot be the nearest; it must still be the
// smallest clearance over every state at the resolution (here recomputed at all of them, in the
// planner's coordinates: yaw scaled by the sweep radius). The straight path passes one post, draws
// away from it and then passes a nearer one: the states a wrong bound would skip.
TEST(BasePathTest, TheReportedClearanceIsTheSmallestOverEveryState) {
  const KinematicChain chain = Ur5();
  const PlatformModel platform = Platform();
  CollisionWorld world;
  world.AddShape("far_post", Box(0.1, 0.1, 1.0), At(1.0, 1.4, 0.5));
  world.AddShape("near_post", Box(0.1, 0.1, 1.0), At(2.6, -1.1, 0.5));
  const MovingBaseChecker checker(chain, platform, Home(), world);
  const BasePathOptions options = PathOptions();
  const BasePath path = PlanBasePath(checker, Eigen::Vector3d(0, 0, 0),
                                     Eigen::Vector3d(3.6, 0, 0.5), options);
  ASSERT_TRUE(path.found) << path.detail;
  ASSERT_TRUE(path.straight);
  const double radius = checker.sweep_radius_m();
  const Eigen::Vector3d p(0, 0, 0), q(3.6, 0, 0.5 * radius);  // the planner's coordinates
  const int steps = static_cast<int>(std::ceil((q - p).norm() / options.resolution_m));
  std::vector<double> clearance;
  for (int s = 0; s <= steps; ++s) {
    const Eigen::Vector3d c = p + (static_cast<double>(s) / steps) * (q - p);
    clearance.push_back(checker.Clearance(Eigen::Vector3d(c.x(), c.y(), c.z() / radius)));
  }
  const double smallest = *std::min_element(clearance.begin(), clearance.end());
  // The first post's nearest approach: the first state after which the clearance grows.
  std::size_t k = 0;
  while (k + 1 < clearance.size() && clearance[k + 1] <= clearance[k]) ++k;
  ASSERT_LT(smallest, clearance[k] - 0.05) << "the nearest approach must come after the first";
  EXPECT_NEAR(path.clearance_m, smallest, 1e-9);
}

TEST(BasePathTest, AStartOrGoalWithinTheClearanceHasNoPath) {
  const KinematicChain chain = Ur5();
  const PlatformModel platform = Platform();
  const CollisionWorld world = WallWithGap();
  const MovingBaseChecker checker(chain, platform, Home(), world);
  const BasePath into =
      PlanBasePath(checker, Eigen::Vector3d::Zero(), Eigen::Vector3d(1.0, 1.0, 0), PathOptions());
  EXPECT_FALSE(into.found);
  EXPECT_EQ(into.detail, "the placed base is within 0.05 m of the world");
  const BasePath from =
      PlanBasePath(checker, Eigen::Vector3d(1.0, 1.0, 0), Eigen::Vector3d::Zero(), PathOptions());
  EXPECT_FALSE(from.found);
  EXPECT_EQ(from.detail, "the platform's start is within 0.05 m of the world");
  BasePathOptions bad = PathOptions();
  bad.resolution_m = 0;
  EXPECT_EQ(bad.Validate(), Problem("resolution_m", "0", "a finite value > 0"));
  EXPECT_THROW(PlanBasePath(checker, Eigen::Vector3d::Zero(), Eigen::Vector3d(-1, 0, 0), bad),
               ConfigError);
}

TEST(CollisionWorldCloneTest, TheCopyHasTheSameObjectsAndAnswersAndCanGrow) {
  CollisionWorld world = WallWithGap();
  world.AddShape("post", Box(0.1, 0.1, 1.0), At(-1, 0, 0.5));
  world.AddShape("wall", Box(0.1, 0.1, 0.1), At(1, 3, 0.05));
  CollisionWorld copy = world.Clone();
  ASSERT_EQ(copy.num_objects(), world.num_objects());
  ASSERT_EQ(copy.num_shapes(), world.num_shapes());
  for (int s = 0; s < world.num_shapes(); ++s) {
    EXPECT_EQ(copy.shape(s).object_index, world.shape(s).object_index);
    EXPECT_TRUE(copy.shape(s).X_WS.isApprox(world.shape(s).X_WS));
  }
  const auto probe = test_support::Sphere(0.1);
  EXPECT_EQ(copy.SignedDistance(probe, At(0, 0, 0.5))->distance_m,
            world.SignedDistance(probe, At(0, 0, 0.5))->distance_m);
  copy.AddShape("extra", Box(0.1, 0.1, 0.1), At(0, 0, 0.8));
  EXPECT_EQ(world.num_objects(), 2);
  EXPECT_EQ(copy.num_objects(), 3);
}

TEST(CheckObjectFromLinkTest, AnObjectTheBaseStandsInIsCheckedOnlyFromTheGivenLink) {
  const KinematicChain chain = Ur5();
  CollisionWorld world;
  // A slab around the arm's base link (its cylinder is 0.086 m high), below the shoulder's
  // reach: the critical zone's kind of object.
  world.AddShape("zone", Box(0.5, 0.5, 0.1), At(0, 0, 0.04));
  ArmCollisionChecker checker(chain, Eigen::Isometry3d::Identity(), world, 0.01);
  const ClearanceQuery query{0.01, 0.01, -1};
  EXPECT_FALSE(checker.IsValid(Home(), query));
  checker.CheckObjectFromLink(0, 3);
  EXPECT_TRUE(checker.IsValid(Home(), query));
  EXPECT_THROW(checker.CheckObjectFromLink(1, 3), std::invalid_argument);
  EXPECT_THROW(checker.CheckObjectFromLink(0, -1), std::invalid_argument);
}

TEST(PlatformClearanceTest, NearestShapesWithWitnessPointsByHand) {
  const PlatformModel platform = Platform();  // one box, 0.6 x 0.5 x 0.36, centred 0.2 m up
  CollisionWorld world;
  world.AddShape("wall", Box(0.1, 2.0, 1.0), At(0.55, 0, 0.5));    // face at x = 0.5
  world.AddShape("post", Box(0.1, 0.1, 1.0), At(0, -0.40, 0.5));   // face at y = -0.35
  world.AddShape("far", Box(0.1, 0.1, 1.0), At(-2, 0, 0.5));
  const PlatformClearance clearance(platform, world);
  std::array<PlatformObstacle, 4> out;
  const int count = clearance.Nearest(Eigen::Isometry3d::Identity(), 0.5, out.data(), 4);
  ASSERT_EQ(count, 2);  // "far" is beyond the range
  // Nearest first: the post 0.10 m beside the platform's side, then the wall 0.2 m ahead.
  EXPECT_EQ(world.object_name(out[0].object_index), "post");
  EXPECT_NEAR(out[0].distance_m, 0.10, 1e-6);
  EXPECT_TRUE(out[0].n_W.isApprox(Eigen::Vector3d::UnitY(), 1e-6)) << out[0].n_W.transpose();
  EXPECT_NEAR(out[0].p_W_on_platform.y(), -0.25, 1e-6);
  EXPECT_NEAR(out[0].p_W_on_world.y(), -0.35, 1e-6);
  EXPECT_EQ(world.object_name(out[1].object_index), "wall");
  EXPECT_NEAR(out[1].distance_m, 0.2, 1e-6);
  EXPECT_TRUE(out[1].n_W.isApprox(-Eigen::Vector3d::UnitX(), 1e-6)) << out[1].n_W.transpose();
  EXPECT_NEAR(out[1].p_W_on_platform.x(), 0.3, 1e-6);
  // A smaller buffer keeps the nearest; a shorter range drops the wall.
  EXPECT_EQ(clearance.Nearest(Eigen::Isometry3d::Identity(), 0.5, out.data(), 1), 1);
  EXPECT_EQ(world.object_name(out[0].object_index), "post");
  EXPECT_EQ(clearance.Nearest(Eigen::Isometry3d::Identity(), 0.15, out.data(), 4), 1);
  // Turned by 90 deg, the platform's 0.25 m half-width faces the wall and its 0.3 m half-length
  // the post.
  const Eigen::Isometry3d turned = PlatformPoseFromPlanar(Eigen::Vector3d(0, 0, M_PI / 2));
  ASSERT_EQ(clearance.Nearest(turned, 0.5, out.data(), 4), 2);
  EXPECT_NEAR(out[0].distance_m, 0.05, 1e-6);
  EXPECT_NEAR(out[1].distance_m, 0.25, 1e-6);
}

TEST(PlatformClearanceTest, AnOverlapPointsOutAlongTheFloor) {
  const PlatformModel platform = Platform();
  CollisionWorld world;
  world.AddShape("crate", Box(0.4, 0.4, 0.4), At(0.4, 0.1, 0.2));  // into the platform's front
  const PlatformClearance clearance(platform, world);
  std::array<PlatformObstacle, 2> out;
  ASSERT_EQ(clearance.Nearest(Eigen::Isometry3d::Identity(), 0.2, out.data(), 2), 1);
  EXPECT_EQ(out[0].distance_m, 0);
  EXPECT_TRUE(out[0].n_W.isApprox(Eigen::Vector3d(-0.4, -0.1, 0).normalized(), 1e-9))
      << out[0].n_W.transpose();
}

TEST(WrapAngleTest, WrapsIntoMinusPiToPi) {
  EXPECT_NEAR(WrapAngle(3 * M_PI / 2), -M_PI / 2, 1e-12);
  EXPECT_NEAR(WrapAngle(-3 * M_PI / 2), M_PI / 2, 1e-12);
  EXPECT_EQ(WrapAngle(M_PI), M_PI);
  EXPECT_EQ(WrapAngle(-M_PI), M_PI);
  EXPECT_EQ(WrapAngle(0.5), 0.5);
}

}  // namespace
}  // namespace ajar::geometry
