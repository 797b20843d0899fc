// The approach from the kitchen's home (sim/approach.h on geometry::PlanApproach): every mechanism
// of worlds/kitchen.yaml gets a pre-grasp 10 cm in front of its handle, a transit that keeps 2 cm
// from the kitchen and a grasp line that ends on the handle; the home is read (its check against
// the arm: tests/robot/robot_model_test.cpp).
#include "ajar/sim/approach.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>

#include "ajar/config/world_file.h"
#include "ajar/robot/robot_model.h"
#include "ajar/robot/start_grasp.h"
#include "ajar/sim/world_model.h"
#include "test_text.h"
#include "test_worlds.h"

namespace ajar::sim {

using config::ApproachParams;
using config::LoadParamsFromYaml;
using config::LoadWorldFile;
using config::MechanismSpec;
using config::WorldSpec;
using robot::LoadRobotChain;

namespace {

const WorldSpec& Kitchen() {
  static const WorldSpec world = LoadWorldFile(testing::KitchenWorldPath());
  return world;
}

class KitchenApproachTest : public ::testing::TestWithParam<int> {};

TEST_P(KitchenApproachTest, FromHomeToTheHandle) {
  const WorldSpec& kitchen = Kitchen();
  const MechanismSpec& mechanism = kitchen.mechanisms.at(static_cast<std::size_t>(GetParam()));
  SCOPED_TRACE(mechanism.name);
  const geometry::KinematicChain chain = LoadRobotChain(kitchen.robot);
  const geometry::CollisionWorld model = BuildCollisionWorld(kitchen);
  const geometry::ApproachRequest request =
      StartApproachRequest(kitchen, chain, model, mechanism, RobotHome(kitchen));
  EXPECT_EQ(model.object_name(request.target_object), "mechanism/" + mechanism.name);
  const geometry::ApproachOptions options = StartApproachOptions(WorldApproachParams(kitchen), 1);
  const geometry::ApproachPlan plan =
      geometry::PlanApproach(chain, kitchen.robot.X_WB, model, request, options);
  ASSERT_EQ(plan.status, geometry::ApproachStatus::kSolved) << plan.detail;
  EXPECT_GT(plan.path_clearance_m, options.world_clearance_m);
  EXPECT_GT(plan.pregrasp->grasp_clearance_m, options.grasp_clearance_m);
  EXPECT_EQ(plan.transit.waypoints().front(), RobotHome(kitchen));

  // The pre-grasp: the hand 10 cm back from the handle along the approach axis, pointing along it.
  const Eigen::Vector3d d_W = *request.grasp.direction_W;
  geometry::KinematicsData data(chain);
  geometry::ForwardKinematics(chain, kitchen.robot.X_WB, plan.transit.waypoints().back(), &data);
  EXPECT_LT((data.X_WE.translation() - (mechanism.p_WH - 0.10 * d_W)).norm(), 2e-5);
  EXPECT_GT(data.X_WE.linear().col(2).dot(d_W), std::cos(2e-3));
  // The grasp: the hand on the handle, within the tolerances of the start grasp's IK.
  geometry::ForwardKinematics(chain, kitchen.robot.X_WB, plan.grasp.waypoints().back(), &data);
  EXPECT_LT((data.X_WE.translation() - mechanism.p_WH).norm(), 2e-5);
  EXPECT_GT(data.X_WE.linear().col(2).dot(d_W), std::cos(2e-3));
  const controller::JointLimits limits = chain.limits();
  const controller::VectorJ& q_grasp = plan.grasp.waypoints().back();
  EXPECT_TRUE((q_grasp.array() >= limits.lower.array() + options.limit_margin_rad - 1e-12).all());
  EXPECT_TRUE((q_grasp.array() <= limits.upper.array() - options.limit_margin_rad + 1e-12).all());
}

INSTANTIATE_TEST_SUITE_P(EveryMechanism, KitchenApproachTest, ::testing::Range(0, 10),
                         [](const ::testing::TestParamInfo<int>& param) {
                           return Kitchen().mechanisms.at(static_cast<std::size_t>(param.param)).name;
                         });

TEST(RobotHomeTest, TheKitchenHasOneAndAWorldWithoutItSaysSo) {
  WorldSpec kitchen = Kitchen();
  ASSERT_EQ(kitchen.mechanisms.size(), 10u);  // KitchenApproachTest covers every one
  const controller::VectorJ home = RobotHome(kitchen);
  ASSERT_EQ(home.size(), 7);
  EXPECT_NEAR(home[1], -30.0 * M_PI / 180.0, 1e-12);
  EXPECT_NEAR(home[3], 90.0 * M_PI / 180.0, 1e-12);
  kitchen.robot.home_rad.reset();
  try {
    RobotHome(kitchen);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("field 'robot.home_deg': missing"), std::string::npos)
        << e.what();
  }
}

TEST(ApproachParamsTest, TheShippedParametersHaveTheSectionAndItsValuesAreChecked) {
  const ApproachParams& p = WorldApproachParams(Kitchen());
  EXPECT_EQ(p.standoff_m, 0.10);
  EXPECT_EQ(p.motion_resolution_rad, 0.002);
  EXPECT_EQ(p.planning_iterations, 1000);
  EXPECT_EQ(p.planning_time_s, 10.0);
  EXPECT_EQ(StartApproachOptions(p, 7).planning_iterations, 1000u);
  EXPECT_EQ(StartApproachOptions(p, 7).planning_time_s, 10.0);
  EXPECT_EQ(StartBasePathOptions(p, 7).planning_iterations, 1000u);
  EXPECT_EQ(StartApproachOptions(p, 7).seed, 7u);
  EXPECT_EQ(StartApproachOptions(p, 7).Validate(), std::nullopt);
  std::ifstream file(Kitchen().params_path);
  const std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  const auto error = [&](const std::string& from, const std::string& to) {
    try {
      LoadParamsFromYaml(test_support::ReplaceFirst(text, from, to), "params.yaml");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("planning_time_s: 10.0", "planning_time_s: 0").find("field 'approach.planning_time_s'"),
            std::string::npos);
  EXPECT_NE(error("planning_iterations: 1000", "planning_iterations: 0")
                .find("field 'approach.planning_iterations'"),
            std::string::npos);
  EXPECT_NE(error("planning_iterations: 1000", "planning_iterations: 1.5")
                .find("field 'approach.planning_iterations'"),
            std::string::npos);
  // A file written before the field plans with the documented 1000 iterations.
  EXPECT_EQ(LoadParamsFromYaml(test_support::ReplaceFirst(text, "planning_iterations: 1000", ""),
                               "params.yaml")
                .approach->planning_iterations,
            1000);
  EXPECT_NE(error("motion_resolution_rad: 0.002", "motion_resolution: 0.002")
                .find("field 'approach.motion_resolution'"),
            std::string::npos);
  // Without the section a start from home says where it is missing.
  WorldSpec world = Kitchen();
  world.params.approach.reset();
  try {
    WorldApproachParams(world);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("field 'approach': missing"), std::string::npos) << e.what();
  }
}

// The episode's seed is 64-bit, the planner's 32-bit: the planner gets the low half xor the high
// half, so a seed below 2^32 is the planner's seed itself and flipping any one of the 64 bits
// flips exactly one bit of the planner's seed (seeds that differ in the high half only used to
// plan alike: the high half was cut off).
TEST(ApproachSeedTest, EveryBitOfTheEpisodeSeedReachesThePlanner) {
  const ApproachParams& p = WorldApproachParams(Kitchen());
  const auto planner_seed = [&](std::uint64_t seed) { return StartApproachOptions(p, seed).seed; };
  EXPECT_EQ(planner_seed(0), 0u);
  EXPECT_EQ(planner_seed(7), 7u);
  EXPECT_EQ(planner_seed(0xFFFFFFFFull), 0xFFFFFFFFu);
  EXPECT_EQ(planner_seed(0x0000000100000007ull), 6u);           // 7 ^ 1
  EXPECT_EQ(planner_seed(0x0000000500000000ull), 5u);           // 0 ^ 5
  EXPECT_EQ(planner_seed(0x8000000000000000ull), 0x80000000u);  // 0 ^ 0x80000000
  EXPECT_EQ(planner_seed(0xFFFFFFFFFFFFFFFFull), 0u);
  const std::uint64_t seed = 0x0123456789ABCDEFull;
  ASSERT_EQ(planner_seed(seed), 0x01234567u ^ 0x89ABCDEFu);
  for (int bit = 0; bit < 64; ++bit) {
    SCOPED_TRACE(bit);
    EXPECT_EQ(planner_seed(seed ^ (std::uint64_t{1} << bit)),
              planner_seed(seed) ^ (std::uint32_t{1} << (bit % 32)));
  }
}

// The same 64-bit seed plans the same approach (here the left cupboard door, whose random IK
// seeds come from the folded seed).
TEST(ApproachSeedTest, TheSameSeedPlansTheSameApproach) {
  const WorldSpec& kitchen = Kitchen();
  const geometry::KinematicChain chain = LoadRobotChain(kitchen.robot);
  const geometry::CollisionWorld model = BuildCollisionWorld(kitchen);
  const geometry::ApproachRequest request =
      StartApproachRequest(kitchen, chain, model, kitchen.mechanisms.at(0), RobotHome(kitchen));
  const auto plan = [&](std::uint64_t seed) {
    return geometry::PlanApproach(chain, kitchen.robot.X_WB, model, request,
                                  StartApproachOptions(WorldApproachParams(kitchen), seed));
  };
  const geometry::ApproachPlan a = plan(0x0123456789ABCDEFull);
  const geometry::ApproachPlan b = plan(0x0123456789ABCDEFull);
  ASSERT_EQ(a.status, geometry::ApproachStatus::kSolved) << a.detail;
  ASSERT_EQ(b.status, geometry::ApproachStatus::kSolved) << b.detail;
  EXPECT_EQ(a.pregrasp->seed_index, b.pregrasp->seed_index);
  EXPECT_EQ(a.transit.waypoints(), b.transit.waypoints());
  EXPECT_EQ(a.grasp.waypoints(), b.grasp.waypoints());
  EXPECT_EQ(a.path_clearance_m, b.path_clearance_m);
}

}  // namespace
}  // namespace ajar::sim
