// PlanApproach on the LWR in small hand-built scenes: the pre-grasp is where it should be and keeps
// its clearance, a handle behind an obstacle gets a path around it that keeps the clearance at
// every densely checked state, an unreachable handle ends cleanly as no-ik or no-path within the
// planning time, and the same seed gives the same path bit for bit, from two threads at once too.
#include "ajar/geometry/approach_planner.h"

#include <gtest/gtest.h>

#include "config_problem.h"

#include <cmath>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include "test_shapes.h"

namespace ajar::geometry {
namespace {

using test_support::kValid;
using test_support::Problem;

using test_support::At;
using test_support::Box;
using test_support::Cylinder;

const std::string kLwrPath = std::string(AJAR_SOURCE_DIR) + "/worlds/robots/lwr4.urdf";
const Eigen::Isometry3d kBase = Eigen::Isometry3d::Identity();

KinematicChain Lwr() { return KinematicChain::FromUrdfFile(kLwrPath, "lwr_base", "lwr_ee"); }

ApproachOptions Options() {
  ApproachOptions o;
  o.standoff_m = 0.10;
  o.world_clearance_m = 0.02;
  o.self_clearance_m = 0.01;
  o.grasp_clearance_m = 0.01;
  o.limit_margin_rad = 5.0 * M_PI / 180;
  o.motion_resolution_rad = 0.002;
  o.planning_iterations = 100000;
  o.planning_time_s = 1.0;
  o.num_random_ik_seeds = 8;
  o.line_step_m = 0.01;
  o.line_tolerance_m = 0.002;
  o.max_simplify_rounds = 10;
  o.speed_fraction = 0.5;
  o.max_acceleration_rad_per_s2 = 2.0;
  o.ik.max_iterations = 500;
  o.ik.position_tolerance_m = 1e-5;
  o.ik.direction_tolerance_rad = 1e-3;
  o.ik.damping = 0.05;
  o.ik.limit_margin_rad = 5.0 * M_PI / 180;
  o.ik.posture_gain = 0.1;
  o.seed = 1;
  return o;
}

// The arm reaching to its right (-y), elbow bent, hand forward and down.
VectorJ Home() {
  VectorJ q(7);
  q << -1.5, 0.5, 0, 1.3, 0, 1.0, 0;
  return q;
}

// A door panel facing the robot at x = 0.68 with a vertical bar handle 6 cm in front of it, both
// the object "door"; the hand grasps the bar's middle moving along +x.
constexpr double kHandleX = 0.62, kHandleZ = 0.6;
void AddDoor(CollisionWorld* world) {
  world->AddShape("door", Box(0.02, 0.6, 0.8), At(kHandleX + 0.07, 0, kHandleZ));
  world->AddShape("door", Cylinder(0.012, 0.15), At(kHandleX, 0, kHandleZ));
}

ApproachRequest Request(const CollisionWorld& world, const Eigen::Vector3d& p_WH) {
  ApproachRequest request;
  request.q_start = Home();
  request.grasp.p_WE = p_WH;
  request.grasp.direction_W = Eigen::Vector3d::UnitX();
  request.grasp.axis_E = Eigen::Vector3d::UnitZ();
  VectorJ seed(7);
  seed << 0, 0.7, 0, 1.2, 0, -0.3, 0;
  request.ik_seeds = {seed, Home()};
  request.target_object = world.FindObject("door").value_or(-1);
  return request;
}

// The door, and a box where the arm's straight joint-space sweep from home to its free-space
// pre-grasp passes: around its wrist halfway along that line.
CollisionWorld DoorBehindAnObstacle(const KinematicChain& chain) {
  CollisionWorld world;
  AddDoor(&world);
  const ApproachRequest request = Request(world, {kHandleX, 0, kHandleZ});
  const ApproachPlan free_plan = PlanApproach(chain, kBase, world, request, Options());
  if (free_plan.status != ApproachStatus::kSolved) ADD_FAILURE() << free_plan.detail;
  KinematicsData data(chain);
  ForwardKinematics(chain, kBase, 0.5 * (request.q_start + free_plan.pregrasp->q_pregrasp), &data);
  const Eigen::Vector3d p_mid = data.X_WL[6].translation();
  world.AddShape("obstacle", Box(0.15, 0.15, 0.15), At(p_mid.x(), p_mid.y(), p_mid.z()));
  return world;
}

// Every state of the transit (at the check density) and of the grasp line keeps its clearance.
void ExpectClearAtDensity(const KinematicChain& chain, const CollisionWorld& world,
                          const ApproachPlan& plan, const ApproachRequest& request,
                          const ApproachOptions& o) {
  ArmCollisionChecker checker(chain, kBase, world, o.self_clearance_m);
  double min_world = std::numeric_limits<double>::infinity();
  const auto& path = plan.transit.waypoints();
  ASSERT_GE(path.size(), 2u);
  EXPECT_EQ(path.front(), request.q_start);
  EXPECT_EQ(path.back(), plan.pregrasp->q_pregrasp);
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    const int steps = SegmentSteps((path[k + 1] - path[k]).norm(), o.motion_resolution_rad);
    for (int s = 0; s <= steps; ++s) {
      const VectorJ q = path[k] + (static_cast<double>(s) / steps) * (path[k + 1] - path[k]);
      const ArmDistances d = checker.Distances(q, {0, 0, -1}, {1e9, 1e9});
      EXPECT_GT(d.world_m, o.world_clearance_m) << "segment " << k << " state " << s;
      EXPECT_GT(d.self_m, o.self_clearance_m) << "segment " << k << " state " << s;
      min_world = std::min(min_world, d.world_m);
    }
  }
  EXPECT_NEAR(plan.path_clearance_m, min_world, 1e-9);
  const ClearanceQuery grasp{o.grasp_clearance_m, o.self_clearance_m, request.target_object};
  const auto& line = plan.grasp.waypoints();
  for (std::size_t k = 0; k + 1 < line.size(); ++k)
    EXPECT_TRUE(checker.CheckSegment(line[k], line[k + 1], o.motion_resolution_rad, grasp).valid);
}

TEST(ApproachPlannerTest, PreGraspIsAtTheStandoffWithTheGraspsAxisAndKeepsClearance) {
  const KinematicChain chain = Lwr();
  CollisionWorld world;
  AddDoor(&world);
  const ApproachOptions o = Options();
  const Eigen::Vector3d p_WH(kHandleX, 0, kHandleZ);
  const ApproachRequest request = Request(world, p_WH);
  ArmCollisionChecker checker(chain, kBase, world, o.self_clearance_m);
  const std::optional<PreGrasp> pre = PreGraspIk(chain, kBase, &checker, request, o);
  ASSERT_TRUE(pre);
  KinematicsData data(chain);
  ForwardKinematics(chain, kBase, pre->q_pregrasp, &data);
  EXPECT_LT((data.X_WE.translation() - (p_WH - 0.10 * Eigen::Vector3d::UnitX())).norm(), 2e-5);
  EXPECT_GT(data.X_WE.linear().col(2).dot(Eigen::Vector3d::UnitX()), std::cos(2e-3));
  EXPECT_TRUE(checker.IsValid(pre->q_pregrasp, {o.world_clearance_m, o.self_clearance_m, -1}));
  // The line ends on the handle with the same axis, every step 1 cm or less.
  ASSERT_EQ(pre->grasp_line.size(), 11u);
  ForwardKinematics(chain, kBase, pre->grasp_line.back(), &data);
  EXPECT_LT((data.X_WE.translation() - p_WH).norm(), 2e-5);
  EXPECT_GT(data.X_WE.linear().col(2).dot(Eigen::Vector3d::UnitX()), std::cos(2e-3));
  // The hand on the handle is inside the door object: only the grasp line may ignore it.
  EXPECT_FALSE(checker.IsValid(pre->grasp_line.back(), {o.world_clearance_m, 0, -1}));
  // The winner is the farthest from the limits of all seeds that give a line (up to the tie
  // tolerance of the first key, 1e-3).
  EXPECT_GT(pre->limit_margin, 0);
  for (int s = 0; s < static_cast<int>(request.ik_seeds.size()); ++s) {
    ApproachRequest one = request;
    one.ik_seeds = {request.ik_seeds[static_cast<std::size_t>(s)]};
    ApproachOptions no_random = o;
    no_random.num_random_ik_seeds = 0;
    if (const auto alone = PreGraspIk(chain, kBase, &checker, one, no_random)) {
      EXPECT_LE(alone->limit_margin, pre->limit_margin + 1e-3);
    }
  }
}

// The binding joint of the margin is the LWR's elbow, whose angle the grasp itself fixes (the
// shoulder-to-wrist distance): every redundant solution has the same smallest margin up to the
// IK's rounding. That rounding must not choose the posture: a wrist-twisted solution (the one a
// random seed gave the kitchen's cupboard_left, 4.5e-6 ahead on the elbow) loses to the seed
// posture, whose other joints are farther from their limits, whichever seed comes first.
TEST(ApproachPlannerTest, AnElbowTieIsSettledByTheOtherJointsNotByIkRounding) {
  const KinematicChain chain = Lwr();
  CollisionWorld world;
  AddDoor(&world);
  ApproachOptions o = Options();
  o.num_random_ik_seeds = 0;
  const ApproachRequest request = Request(world, {kHandleX, 0, kHandleZ});
  const VectorJ straight = request.ik_seeds.front();  // q2 = q4 = q6 = 0
  const double deg = M_PI / 180;
  std::vector<VectorJ> twisted(3, VectorJ(7));
  twisted[0] << -32.8 * deg, 54.7 * deg, 72.3 * deg, 64.9 * deg, 41.3 * deg, -27.0 * deg, -61.7 * deg;
  twisted[1] << 30 * deg, 50 * deg, -60 * deg, 70 * deg, -40 * deg, -25 * deg, 60 * deg;
  twisted[2] << -20 * deg, 45 * deg, 45 * deg, 70 * deg, 30 * deg, -20 * deg, -45 * deg;
  ArmCollisionChecker checker(chain, kBase, world, o.self_clearance_m);
  const auto solve = [&](std::vector<VectorJ> seeds) {
    ApproachRequest r = request;
    r.ik_seeds = std::move(seeds);
    return PreGraspIk(chain, kBase, &checker, r, o);
  };
  const std::optional<PreGrasp> alone = solve({straight});
  ASSERT_TRUE(alone);
  int ties = 0;
  for (const VectorJ& t : twisted) {
    const std::optional<PreGrasp> other = solve({t});
    if (!other) continue;
    // A tie on the first key, a posture that uses the redundancy.
    if (std::abs(other->limit_margin - alone->limit_margin) > 1e-4) continue;
    if ((other->q_pregrasp - alone->q_pregrasp).cwiseAbs().maxCoeff() < 10 * deg) continue;
    ++ties;
    for (const std::vector<VectorJ>& seeds :
         {std::vector<VectorJ>{straight, t}, std::vector<VectorJ>{t, straight}}) {
      const std::optional<PreGrasp> pre = solve(seeds);
      ASSERT_TRUE(pre);
      EXPECT_LT((pre->q_pregrasp - alone->q_pregrasp).cwiseAbs().maxCoeff(), 1e-9)
          << "seed " << pre->seed_index << " won: margin " << pre->limit_margin << " against "
          << alone->limit_margin;
    }
  }
  EXPECT_GE(ties, 1) << "no twisted seed ties on the elbow: the test means nothing";
}

TEST(ApproachPlannerTest, FreeSpaceApproachIsStraightAndTimedWithinLimits) {
  const KinematicChain chain = Lwr();
  CollisionWorld world;
  AddDoor(&world);
  const ApproachOptions o = Options();
  const ApproachRequest request = Request(world, {kHandleX, 0, kHandleZ});
  const ApproachPlan plan = PlanApproach(chain, kBase, world, request, o);
  ASSERT_EQ(plan.status, ApproachStatus::kSolved) << plan.detail;
  EXPECT_TRUE(plan.straight_transit);
  ExpectClearAtDensity(chain, world, plan, request, o);
  // Timed within half the URDF speed limits.
  const VectorJ v_max = 0.5 * chain.velocity_limits();
  VectorJ q, qd;
  for (double t = 0; t <= plan.transit.duration_s(); t += 0.01) {
    plan.transit.Evaluate(t, &q, &qd);
    for (int i = 0; i < 7; ++i) EXPECT_LE(std::abs(qd[i]), v_max[i] + 1e-9);
  }
  EXPECT_GT(plan.grasp.duration_s(), 0);
  EXPECT_GT(plan.plan_time_ms, 0);
}

TEST(ApproachPlannerTest, HandleBehindAnObstacleGetsAPathAroundItThatKeepsTheClearance) {
  const KinematicChain chain = Lwr();
  const CollisionWorld world = DoorBehindAnObstacle(chain);
  const ApproachOptions o = Options();
  const ApproachRequest request = Request(world, {kHandleX, 0, kHandleZ});
  const ApproachPlan plan = PlanApproach(chain, kBase, world, request, o);
  ASSERT_EQ(plan.status, ApproachStatus::kSolved) << plan.detail;
  EXPECT_FALSE(plan.straight_transit);
  EXPECT_GT(plan.transit.waypoints().size(), 2u);
  ArmCollisionChecker checker(chain, kBase, world, o.self_clearance_m);
  const ClearanceQuery transit{o.world_clearance_m, o.self_clearance_m, -1};
  EXPECT_FALSE(checker.CheckSegment(request.q_start, plan.pregrasp->q_pregrasp,
                                    o.motion_resolution_rad, transit).valid)
      << "the straight line must collide for this test to mean anything";
  ExpectClearAtDensity(chain, world, plan, request, o);
  EXPECT_GT(plan.path_clearance_m, o.world_clearance_m);
}

TEST(ApproachPlannerTest, UnreachableHandleIsNoIk) {
  const KinematicChain chain = Lwr();
  CollisionWorld world;
  world.AddShape("far", Box(0.02, 0.3, 0.3), At(1.6, 0, 0.6));
  const ApproachOptions o = Options();
  const ApproachPlan plan = PlanApproach(chain, kBase, world, Request(world, {1.5, 0, 0.6}), o);
  EXPECT_EQ(plan.status, ApproachStatus::kNoIk);
  EXPECT_FALSE(plan.detail.empty());
  EXPECT_TRUE(plan.transit.empty());
}

bool SamePlan(const ApproachPlan& a, const ApproachPlan& b) {
  if (a.status != b.status || a.transit.waypoints().size() != b.transit.waypoints().size())
    return false;
  for (std::size_t k = 0; k < a.transit.waypoints().size(); ++k) {
    if (a.transit.waypoints()[k] != b.transit.waypoints()[k]) return false;  // bit for bit
    if (a.transit.times_s()[k] != b.transit.times_s()[k]) return false;
  }
  return a.path_clearance_m == b.path_clearance_m && a.planned_waypoints == b.planned_waypoints;
}

// A handle the arm reaches but the planner, given too few iterations, does not get to: no-path,
// on any machine; given too little time (the safety net), plan-timeout.
TEST(ApproachPlannerTest, NoPathWithinTheIterationsAndPlanTimeoutPastTheSafetyNet) {
  const KinematicChain chain = Lwr();
  const CollisionWorld world = DoorBehindAnObstacle(chain);
  ApproachOptions o = Options();
  const ApproachPlan solved = PlanApproach(chain, kBase, world, Request(world, {kHandleX, 0, kHandleZ}), o);
  ASSERT_EQ(solved.status, ApproachStatus::kSolved) << solved.detail;
  ASSERT_FALSE(solved.straight_transit);
  // The stop is a count: a safety net 100 times as long changes nothing of the plan.
  o.planning_time_s = 100;
  EXPECT_TRUE(SamePlan(PlanApproach(chain, kBase, world, Request(world, {kHandleX, 0, kHandleZ}), o),
                       solved));
  o.planning_iterations = 1;
  const ApproachPlan few = PlanApproach(chain, kBase, world, Request(world, {kHandleX, 0, kHandleZ}), o);
  EXPECT_EQ(few.status, ApproachStatus::kNoPath);
  EXPECT_EQ(few.detail, "RRTConnect found no path in 1 iterations");
  EXPECT_TRUE(few.pregrasp);
  EXPECT_TRUE(few.transit.empty());
  o = Options();
  o.planning_time_s = 1e-6;
  const ApproachPlan plan = PlanApproach(chain, kBase, world, Request(world, {kHandleX, 0, kHandleZ}), o);
  EXPECT_EQ(plan.status, ApproachStatus::kPlanTimeout);
  EXPECT_STREQ(ApproachStatusName(plan.status), "plan-timeout");
  EXPECT_TRUE(plan.pregrasp);
  EXPECT_TRUE(plan.transit.empty());
  // Had the planner searched on past its limit it would have solved: the status says it did not.
  // (No bound on plan_time_ms: a wall time, which a loaded machine under a sanitizer stretches.)
}

TEST(ApproachPlannerTest, StartInCollisionIsReported) {
  const KinematicChain chain = Lwr();
  CollisionWorld world;
  AddDoor(&world);
  KinematicsData data(chain);
  ForwardKinematics(chain, kBase, Home(), &data);
  const Eigen::Vector3d p_WE = data.X_WE.translation();
  world.AddShape("on_the_hand", Box(0.05, 0.05, 0.05), At(p_WE.x(), p_WE.y(), p_WE.z()));
  const ApproachPlan plan =
      PlanApproach(chain, kBase, world, Request(world, {kHandleX, 0, kHandleZ}), Options());
  EXPECT_EQ(plan.status, ApproachStatus::kStartInvalid);
}


TEST(ApproachPlannerTest, SameSeedSamePathAlsoFromTwoThreads) {
  const KinematicChain chain = Lwr();
  const CollisionWorld world = DoorBehindAnObstacle(chain);
  const ApproachOptions o = Options();
  const ApproachRequest request = Request(world, {kHandleX, 0, kHandleZ});

  const ApproachPlan first = PlanApproach(chain, kBase, world, request, o);
  ASSERT_EQ(first.status, ApproachStatus::kSolved);
  ASSERT_FALSE(first.straight_transit);  // OMPL ran
  const ApproachPlan again = PlanApproach(chain, kBase, world, request, o);
  EXPECT_TRUE(SamePlan(first, again));

  // Two threads at once, each planning the same seed and (in between) another seed, so the order
  // in which OMPL makes its generators differs between the threads and the runs.
  ApproachPlan in_thread[2];
  std::thread threads[2];
  for (int t = 0; t < 2; ++t) {
    threads[t] = std::thread([&, t] {
      ApproachOptions other = o;
      other.seed = 100 + static_cast<std::uint32_t>(t);
      if (t == 1) PlanApproach(chain, kBase, world, request, other);
      in_thread[t] = PlanApproach(chain, kBase, world, request, o);
      if (t == 0) PlanApproach(chain, kBase, world, request, other);
    });
  }
  for (auto& thread : threads) thread.join();
  EXPECT_TRUE(SamePlan(first, in_thread[0]));
  EXPECT_TRUE(SamePlan(first, in_thread[1]));

  // Another seed plans another path (the seed reaches the planner at all).
  ApproachOptions other = o;
  other.seed = 2;
  EXPECT_FALSE(SamePlan(first, PlanApproach(chain, kBase, world, request, other)));
}

TEST(ApproachPlannerTest, RejectsBadOptionsAndRequests) {
  ApproachOptions o = Options();
  EXPECT_EQ(o.Validate(), kValid);
  o.standoff_m = -1;
  EXPECT_EQ(o.Validate(), Problem("standoff_m", "-1", "a finite value > 0"));
  // A combination only the whole can judge: the pre-grasp's IK margin against the planning space's.
  o = Options();
  o.ik.limit_margin_rad = 0;
  ASSERT_TRUE(o.Validate());
  EXPECT_EQ(o.Validate()->field, "ik.limit_margin_rad");
  EXPECT_EQ(o.Validate()->value, "0");
  EXPECT_NE(o.Validate()->expected.find("at least limit_margin_rad"), std::string::npos);
  const KinematicChain chain = Lwr();
  CollisionWorld world;
  AddDoor(&world);
  ApproachRequest request = Request(world, {kHandleX, 0, kHandleZ});
  EXPECT_THROW(PlanApproach(chain, kBase, world, request, o), ConfigError);
  request.grasp.direction_W.reset();
  EXPECT_THROW(PlanApproach(chain, kBase, world, request, Options()), std::invalid_argument);
  request = Request(world, {kHandleX, 0, kHandleZ});
  request.q_start = VectorJ::Zero(6);
  EXPECT_THROW(PlanApproach(chain, kBase, world, request, Options()), std::invalid_argument);
}

}  // namespace
}  // namespace ajar::geometry
