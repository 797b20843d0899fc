// Task tests of the pull controller over the kitchen (kitchen.yaml of the installed ajar's data
// folder, <prefix>/share/ajar). A straight pull along the guess opens the two drawers; on every
// other mechanism of the kitchen it fails (`ajar run --controller-plugin
// libpull_controller_plugin.so`, README.md): the doors' handles leave the line and the pull ends
// at the time limit, well short of the target and with a large force across the door; the sash
// (5 kg, lifted) does not rise under a 3 cm lead; the crank turns a little. One door stands for
// them here, and the test fails if it opens: then this documentation is wrong.
#include <gtest/gtest.h>

#include <memory>

#include "ajar/config/data_dir.h"
#include "ajar/config/world_file.h"
#include "ajar/testing/task_test.h"
#include "pull_controller.h"

namespace {

using ajar::testing::RunTask;
using ajar::testing::TaskExpectations;

const ajar::config::WorldSpec& Kitchen() {
  static const ajar::config::WorldSpec world =
      ajar::config::LoadWorldFile(ajar::config::DataDir() + "/kitchen.yaml");
  return world;
}

ajar::robot::ControllerFactory Pull() {
  return {"pull", std::nullopt, [](const ajar::robot::ControllerContext& context) {
            return std::make_unique<pull_example::PullController>(context);
          }};
}

constexpr double kForceLimit_N = 40;  // the drawers take 10.5 and 22.4 N

TEST(PullControllerTask, OpensTheDrawer) {
  EXPECT_TRUE(RunTask(Kitchen(), "drawer", Pull(),
                      TaskExpectations().OpenedToTarget().WithinTime(6).PeakForceBelow(kForceLimit_N)));
}

TEST(PullControllerTask, OpensTheStiffDrawer) {
  EXPECT_TRUE(RunTask(Kitchen(), "drawer_stiff", Pull(),
                      TaskExpectations().OpenedToTarget().WithinTime(6).PeakForceBelow(kForceLimit_N)));
}

// The limitation, documented: a straight pull does not open a hinged door.
TEST(PullControllerTask, DoesNotOpenTheMicrowaveDoor) {
  ajar::sim::EpisodeResult result;
  const ::testing::AssertionResult opened =
      RunTask(Kitchen(), "microwave", Pull(), TaskExpectations().OpenedToTarget(), {}, &result);
  EXPECT_FALSE(opened);
  EXPECT_EQ(result.reason, "time-limit");
  EXPECT_LT(result.opening, 0.6 * result.target);
}

// The package finds its data beside its installed libraries (ajar/config/data_dir.h), not in a
// source tree.
TEST(PullControllerTask, TheKitchenComesFromTheInstalledPackage) {
  const std::string dir = ajar::config::DataDir();
  EXPECT_EQ(dir.substr(dir.size() - 11), "/share/ajar") << dir;
}

}  // namespace
