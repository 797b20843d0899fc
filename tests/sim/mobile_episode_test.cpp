// End-to-end episodes of the mobile manipulator (Sec. 2.3, 3.1) in worlds/mobile.yaml, with the
// one shipped parameter set: what a user asks of it.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "ajar/config/world_file.h"
#include "ajar/sim/episode.h"
#include "test_worlds.h"

namespace ajar::sim {

using config::LoadWorldFile;
using config::WorldSpec;
using robot::ControllerKind;

namespace {

constexpr double kForceBound_N = 66;       // the force limit (60 N) plus 10 %
constexpr double kMinLimitMargin_deg = 5;  // the bar for every joint

class MobileEpisodeTest : public ::testing::Test {
 protected:
  MobileEpisodeTest() : world_(LoadWorldFile(testing::MobileWorldPath())) {}
  EpisodeResult Run(const std::string& mechanism, const WorldSpec& world) const {
    return RunEpisode(world, *world.FindMechanism(mechanism), EpisodeOptions{});
  }
  WorldSpec world_;
};

// Sec. 3.1's three kinds (a cupboard door, a drawer, a microwave) open with one program and one
// parameter set, the base moving, the arm outside the critical zone and its joints clear of their
// limits all the way.
TEST_F(MobileEpisodeTest, OpensTheDoorTheDrawerAndTheMicrowave) {
  for (const char* name : {"cupboard_door", "drawer", "microwave"}) {
    SCOPED_TRACE(name);
    const EpisodeResult r = Run(name, world_);
    EXPECT_TRUE(r.success) << r.reason;
    EXPECT_EQ(r.controller, "cartesian");
    ASSERT_TRUE(r.has_base);
    EXPECT_GT(r.min_arm_zone_distance_m, 0.0);
    EXPECT_GT(r.min_arm_base_distance_m, r.min_arm_zone_distance_m);
    EXPECT_GT(r.min_joint_limit_margin_deg, kMinLimitMargin_deg);
    EXPECT_LT(r.peak_force_N, kForceBound_N);
    EXPECT_EQ(r.arm_contact_time_s, 0.0) << r.first_contact;
    EXPECT_GT(r.base_travel_m, 0.3);  // the base did the work the arm could not
    EXPECT_LT(r.max_estimate_error_deg, 5.0);
  }
}

// The base is what makes it work: held still, the arm's elbow reaches its limit with the door at
// about 60 deg, and the drawer comes out only with the arm folded into the critical zone.
TEST_F(MobileEpisodeTest, WithTheBaseHeldStillTheArmAloneFails) {
  WorldSpec held = world_;
  held.params.mobile->base.enabled = false;
  const EpisodeResult door = Run("cupboard_door", held);
  EXPECT_FALSE(door.success);
  EXPECT_LT(door.opening, 80 * M_PI / 180);
  EXPECT_LT(door.base_travel_m, 0.01);  // the drives hold it (up to their 2000 N bound)
  const EpisodeResult drawer = Run("drawer", held);
  EXPECT_LT(drawer.min_arm_zone_distance_m, 0.0);
}

// The paper's second behaviour: the base moves only when the joints near their limits (F below
// a threshold). It still opens the door, with the base travelling less than under "always".
TEST_F(MobileEpisodeTest, NearLimitsModeMovesTheBaseOnlyWhenNeeded) {
  WorldSpec lazy = world_;
  controller::BaseQualityParams& quality = lazy.params.mobile->base.workspace;
  quality.mode = controller::QualityMode::kNearLimits;
  quality.threshold = -0.01;
  quality.band = 0.01;
  const EpisodeResult always = Run("cupboard_door", world_);
  const EpisodeResult near_limits = Run("cupboard_door", lazy);
  EXPECT_TRUE(near_limits.success) << near_limits.reason;
  EXPECT_GT(near_limits.min_arm_zone_distance_m, 0.0);
  EXPECT_GT(near_limits.min_joint_limit_margin_deg, kMinLimitMargin_deg);
  EXPECT_LT(near_limits.base_travel_m, 0.5 * always.base_travel_m);
  EXPECT_GT(near_limits.base_travel_m, 0.1);  // but it did move
}

TEST_F(MobileEpisodeTest, JointLawsNeedATorqueControlledArm) {
  EpisodeOptions options;
  options.controller = ControllerKind::kJoint;
  EXPECT_NE(ControllerMismatch(world_, ControllerKind::kJoint).find("torque-controlled"), std::string::npos);
  EXPECT_THROW(RunEpisode(world_, 0, options), ConfigError);
  const WorldSpec kitchen = LoadWorldFile(testing::KitchenWorldPath());
  EXPECT_NE(ControllerMismatch(kitchen, ControllerKind::kCartesian).find("mobile base"), std::string::npos);
  EXPECT_EQ(ControllerMismatch(kitchen, ControllerKind::kFollow), "");
}

TEST_F(MobileEpisodeTest, RunsAreBitIdentical) {
  const EpisodeResult a = Run("drawer", world_);
  const EpisodeResult b = Run("drawer", world_);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.opening, b.opening);
  EXPECT_EQ(a.peak_force_N, b.peak_force_N);
  EXPECT_EQ(a.base_travel_m, b.base_travel_m);
  EXPECT_EQ(a.min_arm_zone_distance_m, b.min_arm_zone_distance_m);
}

// The kitchen for the mobile manipulator, from the handle: every mechanism opens. Two of ajar's
// additions are what this needs (each switchable off for the paper's law):
// - estimator.reversal_guard: the left door swung back and its 100 ms estimate turned by 180 deg,
//   and the crank's with it (max_estimate_error_deg 180): now 20-23 deg, the crank's lag.
// - mobile.measured_force: the crank, once the UR5's shoulder reaches -180 deg, was turned back
//   and blocked at 241 N (the base went on dragging the hand); the limit on the wrist sensor's
//   force stands the base, and the crank turns once. The impact of that moment stays (one step at
//   241 N, 99th percentile 128 N: asserted as it is so that a change shows). The 5 kg sash, which
//   the commanded force held at 60 N too slowly, opens.
// The UR5-class arm's servo is model-based (computed torque, w dt <= 0.1), so a light link's
// inertia does not enter its stability: with its hand replaced by a bare 1.2 kg flange of
// `inertia` kg m^2 about its axis (robot.tool; the grasp point on the flange's face), at the
// shipped bandwidth and at the highest the reader takes at 1 kHz, no episode diverges, kicks the
// handle at its start or loses the grasp.
TEST(MobileServoTest, ABareLightFlangeNeitherDivergesNorKicksAtAnyBandwidth) {
  for (const double inertia : {1e-3, 1e-5}) {
    const std::string flange =
        (std::filesystem::temp_directory_path() / "ajar_light_flange.urdf").string();
    const double side = 0.5 * inertia;  // about the two axes across the flange
    std::ofstream(flange) << "<robot name=\"light_flange\">\n"
                             "  <link name=\"flange_plate\"><inertial><origin xyz=\"0 0 0.01\"/>"
                             "<mass value=\"1.2\"/><inertia ixx=\""
                          << side << "\" ixy=\"0\" ixz=\"0\" iyy=\"" << side
                          << "\" iyz=\"0\" izz=\"" << inertia
                          << "\"/></inertial></link>\n"
                             "  <joint name=\"face_joint\" type=\"fixed\"><parent link=\"flange_plate\"/>"
                             "<child link=\"flange_face\"/><origin xyz=\"0 0 0.02\"/></joint>\n"
                             "  <link name=\"flange_face\"/>\n</robot>\n";
    const std::string path = testing::WriteWorldWith(
        testing::MobileWorldPath(), "  model: ur5_mobile\n",
        "  tool: {urdf: " + flange + ", grasp_link: flange_face}\n", "ajar_light_flange.yaml");
    const WorldSpec shipped = LoadWorldFile(path);
    ASSERT_TRUE(shipped.robot.tool);
    for (const double bandwidth_hz :
         {shipped.robot.servo.bandwidth_hz, 0.1 / (2 * M_PI * shipped.time_step_s)}) {
      WorldSpec world = shipped;
      world.robot.servo.bandwidth_hz = bandwidth_hz;
      // (The microwave's handle is out of reach of the hand 0.14 m shorter from its task's base
      // pose: the start's IK fails, no-ik.)
      for (const char* name : {"cupboard_door", "drawer"}) {
        const int m = *world.FindMechanism(name);
        config::MechanismSpec& mechanism = world.mechanisms[static_cast<std::size_t>(m)];
        SCOPED_TRACE(mechanism.name + ", " + std::to_string(inertia) + " kg m^2 at " +
                     std::to_string(bandwidth_hz) + " Hz");
        mechanism.time_limit_s = 2.0;  // long enough to diverge, short enough for the suite
        const EpisodeResult r = RunEpisode(world, m, EpisodeOptions{});
        EXPECT_EQ(r.reason.rfind("diverged", 0), std::string::npos) << r.reason;
        EXPECT_GT(r.time_s, 1.0) << r.reason;
        EXPECT_LE(r.start_peak_force_N, world.params.force_limit.limit_N);
        EXPECT_LT(r.max_grasp_error_m, 0.01);
      }
    }
  }
}

TEST(MobileKitchenTest, FromTheHandleEveryMechanismOpens) {
  const WorldSpec kitchen = LoadWorldFile(testing::SourcePath("worlds/kitchen_mobile.yaml"));
  for (std::size_t i = 0; i < kitchen.mechanisms.size(); ++i) {
    const std::string& name = kitchen.mechanisms[i].name;
    SCOPED_TRACE(name);
    EpisodeOptions options;
    options.start = EpisodeStart::kGrasped;
    const EpisodeResult r = RunEpisode(kitchen, static_cast<int>(i), options);
    EXPECT_TRUE(r.success) << r.reason;
    EXPECT_LT(r.max_estimate_error_deg, 45.0);
    EXPECT_GT(r.min_arm_zone_distance_m, 0.0);
    if (name == "crank") {
      EXPECT_LT(r.p99_force_N, 130.0);
    } else {
      EXPECT_LT(r.peak_force_N, kForceBound_N);
    }
  }
}

}  // namespace
}  // namespace ajar::sim
