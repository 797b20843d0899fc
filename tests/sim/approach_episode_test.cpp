// End-to-end: episodes of worlds/kitchen.yaml that start from home. The LWR plans its approach on
// its own model, follows it in Bullet under joint impedance without touching anything, grasps the
// handle, and the set-point controller opens the mechanism; planning failures, and an approach
// that touches something or ends off the handle, end as results.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>
#include <string>
#include <utility>

#include "ajar/config/world_file.h"
#include "ajar/robot/robot_model.h"
#include "ajar/robot/start_grasp.h"
#include "ajar/sim/approach.h"
#include "ajar/sim/episode.h"
#include "ajar/sim/world_model.h"
#include "test_worlds.h"

namespace ajar::sim {

using config::FurnitureSpec;
using config::LoadWorldFile;
using config::MechanismSpec;
using config::WorldSpec;
using robot::LoadRobotChain;

namespace {

const WorldSpec& Kitchen() {
  static const WorldSpec world = LoadWorldFile(testing::KitchenWorldPath());
  return world;
}

EpisodeResult FromHome(const WorldSpec& world, int mechanism, std::uint64_t seed = 0) {
  EpisodeOptions options;
  options.start = EpisodeStart::kHome;
  options.seed = seed;
  return RunEpisode(world, mechanism, options);
}

class KitchenFromHomeTest : public ::testing::TestWithParam<int> {};

TEST_P(KitchenFromHomeTest, ApproachesGraspsAndOpens) {
  const MechanismSpec& mechanism = Kitchen().mechanisms.at(static_cast<std::size_t>(GetParam()));
  const EpisodeResult r = FromHome(Kitchen(), GetParam());
  EXPECT_TRUE(r.success) << mechanism.name << ": " << r.reason << " (first contact '"
                         << r.first_contact << "')";
  EXPECT_EQ(r.reason, "target-reached");
  EXPECT_TRUE(r.approached);
  EXPECT_GT(r.plan_time_ms, 0);
  EXPECT_GT(r.path_clearance_m, Kitchen().params.approach->world_clearance_m);
  // The approach takes simulated time of its own; the opening is timed from the hand-over.
  EXPECT_GT(r.approach_time_s, 1.0);
  EXPECT_NEAR(r.sim_time_s, r.approach_time_s + r.time_s, 1e-9);
  EXPECT_LT(r.time_s, mechanism.time_limit_s);
  EXPECT_GE(r.opening, r.target);
  EXPECT_LT(r.max_grasp_error_m, 0.01);
}

INSTANTIATE_TEST_SUITE_P(EveryMechanism, KitchenFromHomeTest, ::testing::Range(0, 10),
                         [](const ::testing::TestParamInfo<int>& param) {
                           return Kitchen().mechanisms.at(static_cast<std::size_t>(param.param)).name;
                         });

TEST(FromHomeTest, TheSameSeedGivesTheSameEpisode) {
  const EpisodeResult a = FromHome(Kitchen(), 0, 3);
  const EpisodeResult b = FromHome(Kitchen(), 0, 3);
  ASSERT_TRUE(a.success) << a.reason;
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.opening, b.opening);
  EXPECT_EQ(a.approach_time_s, b.approach_time_s);
  EXPECT_EQ(a.path_clearance_m, b.path_clearance_m);
  EXPECT_EQ(a.peak_force_N, b.peak_force_N);
}

// A box (furniture: in Bullet and in the robot's model alike) where the arm's wrist passes halfway
// along the straight transit to the left cupboard door: OMPL plans around it, and Bullet, the
// truth, sees the executed path touch nothing.
TEST(FromHomeTest, APlannedPathAroundAnObstacleTouchesNothingInBullet) {
  WorldSpec world = Kitchen();
  const int door = *world.FindMechanism("cupboard_left");
  const geometry::KinematicChain chain = LoadRobotChain(world.robot);
  const auto plan = [&]() {
    const geometry::CollisionWorld model = BuildCollisionWorld(world);
    return geometry::PlanApproach(
        chain, world.robot.X_WB, model,
        StartApproachRequest(world, chain, model, world.mechanisms[static_cast<std::size_t>(door)],
                             RobotHome(world)),
        StartApproachOptions(WorldApproachParams(world), 0));
  };
  const geometry::ApproachPlan free = plan();
  ASSERT_EQ(free.status, geometry::ApproachStatus::kSolved) << free.detail;
  ASSERT_TRUE(free.straight_transit);
  geometry::KinematicsData data(chain);
  geometry::ForwardKinematics(chain, world.robot.X_WB,
                              0.5 * (RobotHome(world) + free.pregrasp->q_pregrasp), &data);
  FurnitureSpec box;
  box.name = "obstacle";
  box.X_WF.translation() = data.X_WL[6].translation();
  box.shape.kind = geometry::CollisionShape::Kind::kBox;
  box.shape.box_size_m = Eigen::Vector3d(0.12, 0.12, 0.12);
  world.furniture.push_back(box);
  const geometry::ApproachPlan around = plan();
  ASSERT_EQ(around.status, geometry::ApproachStatus::kSolved) << around.detail;
  EXPECT_FALSE(around.straight_transit);  // the straight segment is blocked: OMPL planned

  const EpisodeResult r = FromHome(world, door);
  EXPECT_TRUE(r.success) << r.reason << " (first contact '" << r.first_contact << "')";
  EXPECT_EQ(r.arm_contact_time_s, 0);
  EXPECT_GT(r.path_clearance_m, 0.02);
}

// The kitchen's plan to the left cupboard door (its transit is the straight joint segment).
geometry::ApproachPlan PlanToTheLeftDoor(const WorldSpec& world) {
  const geometry::KinematicChain chain = LoadRobotChain(world.robot);
  const geometry::CollisionWorld model = BuildCollisionWorld(world);
  const auto door = static_cast<std::size_t>(*world.FindMechanism("cupboard_left"));
  return geometry::PlanApproach(chain, world.robot.X_WB, model,
                                StartApproachRequest(world, chain, model, world.mechanisms.at(door),
                                                     RobotHome(world)),
                                StartApproachOptions(WorldApproachParams(world), 0));
}

// A box the robot's model lacks (`unmodelled: true` in the world file) where the arm's wrist passes
// halfway along the straight transit to the left cupboard door: the planner, on the robot's model,
// plans the same path as without it, and in Bullet, the truth, the arm's wrist touches the box
// (at 0.517 s of the 1.44 s transit when measured) and the episode ends on that step.
TEST(FromHomeTest, AnObstacleTheRobotsModelLacksEndsTheApproachAtTheContact) {
  const WorldSpec& kitchen = Kitchen();
  const geometry::ApproachPlan free = PlanToTheLeftDoor(kitchen);
  ASSERT_EQ(free.status, geometry::ApproachStatus::kSolved) << free.detail;
  ASSERT_TRUE(free.straight_transit);
  const geometry::KinematicChain chain = LoadRobotChain(kitchen.robot);
  geometry::KinematicsData data(chain);
  geometry::ForwardKinematics(chain, kitchen.robot.X_WB,
                              0.5 * (RobotHome(kitchen) + free.pregrasp->q_pregrasp), &data);
  const Eigen::Vector3d p_W = data.X_WL[6].translation();
  std::ostringstream box;
  box << std::setprecision(17) << "  - name: unknown_box\n    size_m: [0.12, 0.12, 0.12]\n"
      << "    pose: {xyz_m: [" << p_W.x() << ", " << p_W.y() << ", " << p_W.z()
      << "], rpy_deg: [0, 0, 0]}\n    unmodelled: true\n";
  const std::string path = testing::WriteWorldWith(testing::KitchenWorldPath(), "furniture:\n",
                                                    box.str(), "ajar_kitchen_unmodelled_box.yaml");
  const WorldSpec world = LoadWorldFile(path);
  std::filesystem::remove(path);
  ASSERT_EQ(world.furniture.front().name, "unknown_box");  // written first
  ASSERT_TRUE(world.furniture.front().unmodelled);

  // The planner does not know the box: the same plan as without it.
  const geometry::ApproachPlan plan = PlanToTheLeftDoor(world);
  ASSERT_EQ(plan.status, geometry::ApproachStatus::kSolved) << plan.detail;
  EXPECT_TRUE(plan.straight_transit);
  EXPECT_EQ(plan.transit.waypoints(), free.transit.waypoints());
  EXPECT_EQ(plan.path_clearance_m, free.path_clearance_m);

  const EpisodeResult r = FromHome(world, *world.FindMechanism("cupboard_left"));
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.reason, "approach-collision");
  EXPECT_TRUE(r.approached);
  // The first contact is an arm link on the box, and the episode ends on that step.
  const auto tilde = r.first_contact.find(" ~ ");
  ASSERT_NE(tilde, std::string::npos) << r.first_contact;
  std::string a = r.first_contact.substr(0, tilde), b = r.first_contact.substr(tilde + 3);
  if (b.rfind("arm/", 0) == 0) std::swap(a, b);
  EXPECT_EQ(a.rfind("arm/lwr_link", 0), 0u) << r.first_contact;
  EXPECT_EQ(b, "furniture/unknown_box") << r.first_contact;
  EXPECT_NEAR(r.arm_contact_time_s, world.time_step_s, 1e-12);
  EXPECT_GT(r.max_contact_force_N, 0);
  // Early: on the transit, before the wrist reaches the box's centre (halfway, the segment's
  // timing is symmetric), and the set-point controller never took over.
  EXPECT_GT(r.sim_time_s, 0);
  EXPECT_LT(r.sim_time_s, 0.5 * plan.transit.duration_s());
  EXPECT_EQ(r.approach_time_s, r.sim_time_s);
  EXPECT_EQ(r.steps, std::lround(r.sim_time_s / world.time_step_s));
  EXPECT_EQ(r.time_s, 0);
  // Cleanly: the door untouched, no grasp, nothing diverged.
  EXPECT_NEAR(r.opening, 0, 1e-6);
  EXPECT_EQ(r.max_grasp_error_m, 0);
  EXPECT_TRUE(std::isfinite(r.wall_time_s));
}

// Motors that cannot hold the arm where the grasp line ends (the faults section's
// torque_limit_scale): at the left cupboard door's grasp, joint 2 needs 42.3 Nm against gravity,
// 24.0 % of its 176 Nm, while the transit needs at most 19.1 % of any joint's limit. At 23 % the
// arm follows the transit, sags on the grasp line, and the hand ends it far from the handle
// (13.6 cm when measured): the grasp is not closed, without a contact. At 25 % it opens the door.
TEST(FromHomeTest, MotorsTooWeakToHoldTheGraspMissTheHandle) {
  const WorldSpec& kitchen = Kitchen();
  const int door = *kitchen.FindMechanism("cupboard_left");
  const geometry::ApproachPlan plan = PlanToTheLeftDoor(kitchen);
  ASSERT_EQ(plan.status, geometry::ApproachStatus::kSolved) << plan.detail;
  const geometry::KinematicChain chain = LoadRobotChain(kitchen.robot);
  geometry::KinematicsData data(chain);
  // |g(q)| / the effort limits (n x 1): the share of each motor's torque that holds the arm at q.
  const auto share_of_limits = [&](const controller::VectorJ& q) {
    geometry::ForwardKinematics(chain, kitchen.robot.X_WB, q, &data);
    controller::VectorJ g;
    geometry::GravityTorques(chain, data, kitchen.gravity_W, &g);
    return controller::VectorJ(g.cwiseAbs().cwiseQuotient(chain.effort_limits()));
  };
  const controller::VectorJ at_grasp = share_of_limits(plan.grasp.waypoints().back());
  EXPECT_NEAR(at_grasp[1], 42.3 / 176, 0.001);
  EXPECT_EQ(at_grasp.maxCoeff(), at_grasp[1]);
  double transit_share = 0;  // the largest along the transit, every 10 ms
  controller::VectorJ q, qdot;
  for (double t_s = 0; t_s <= plan.transit.duration_s(); t_s += 0.01) {
    plan.transit.Evaluate(t_s, &q, &qdot);
    transit_share = std::max(transit_share, share_of_limits(q).maxCoeff());
  }
  EXPECT_LT(transit_share, 0.191);

  WorldSpec weak = kitchen;
  weak.params.faults.torque_limit_scale = 0.23;
  const EpisodeResult r = FromHome(weak, door);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.reason, "approach-missed");
  EXPECT_TRUE(r.approached);
  // Nothing touched: it is the miss check at the end of the grasp line that ends it.
  EXPECT_EQ(r.first_contact, "");
  EXPECT_EQ(r.arm_contact_time_s, 0);
  // It ends when the grasp line and its hold are over (each phase's set-point is held 0.3 s),
  // before the grasp and its settle; the set-point controller never took over.
  const double dt = kitchen.time_step_s;
  const double line_end_s = dt * (std::ceil((plan.transit.duration_s() + 0.3) / dt) +
                                  std::ceil((plan.grasp.duration_s() + 0.3) / dt));
  EXPECT_NEAR(r.sim_time_s, line_end_s, 1e-9);
  EXPECT_EQ(r.approach_time_s, r.sim_time_s);
  EXPECT_EQ(r.time_s, 0);
  EXPECT_EQ(r.steps, std::lround(r.sim_time_s / dt));
  EXPECT_NEAR(r.opening, 0, 1e-6);
  EXPECT_EQ(r.max_grasp_error_m, 0);

  // Enough to hold the grasp: the same approach then grasps and opens the door.
  weak.params.faults.torque_limit_scale = 0.25;
  const EpisodeResult strong_enough = FromHome(weak, door);
  EXPECT_TRUE(strong_enough.success) << strong_enough.reason;
  EXPECT_NEAR(strong_enough.approach_time_s, line_end_s + 0.2, 1e-9);  // + the grasp's settle
}

// bench/suites/from_home.yaml's seed 0 on the left cupboard door (its perturbed mechanism, its
// sensor seed). Its pre-grasp IK's random seeds gave a wrist-twisted solution, q = (-32.8, 54.7,
// 72.3, 64.9, 41.3, -27.0, -61.7) deg, that tied with the seed posture's (0, 36.9, 0, 64.9, 0,
// -11.9, 0) on the elbow's margin, which the grasp fixes, and won by IK rounding (4.5e-6). Its joint
// damping wound up 95 N of hand force on top of the controller's 57 N (188 N at the peak); at 59
// deg the wound-up arm whipped the door, bounced it back, the estimate turned 180 deg and the
// controller shut the door and pushed it into its stop until it gave up: blocked. The pre-grasp is
// now the seed posture's, and the door opens as from the other seeds.
TEST(FromHomeTest, TheLeftDoorOpensFromTheSuitesSeedZero) {
  WorldSpec world = Kitchen();
  const int door = *world.FindMechanism("cupboard_left");
  MechanismSpec& m = world.mechanisms.at(static_cast<std::size_t>(door));
  const double mass_kg = 2.430784284144672;  // as bench/suite.cpp's EpisodeWorld perturbs it
  m.inertial.I_C_L *= mass_kg / m.inertial.mass_kg;
  m.inertial.mass_kg = mass_kg;
  m.damping = 0.20814040211406018;
  m.friction = 0.2452714321591714;
  const EpisodeResult r = FromHome(world, door, 10575929415531973577ull);
  EXPECT_TRUE(r.success) << r.reason << ", opening " << r.opening;
  EXPECT_EQ(r.reason, "target-reached");
  EXPECT_LT(r.peak_force_N, 40);
  EXPECT_LT(r.max_estimate_error_deg, 10);
  EXPECT_GT(r.min_joint_limit_margin_deg, 15);
}

TEST(FromHomeTest, AHandleOutOfReachIsNoIkBeforeAnySimulation) {
  WorldSpec world = Kitchen();
  world.mechanisms[0].p_WH += Eigen::Vector3d(2.0, 0, 0);  // the robot's belief: 2.75 m ahead
  const EpisodeResult r = FromHome(world, 0);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.reason, "no-ik");
  EXPECT_TRUE(r.approached);
  EXPECT_EQ(r.steps, 0);
}

}  // namespace
}  // namespace ajar::sim
