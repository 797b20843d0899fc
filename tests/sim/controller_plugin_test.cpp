// Controller plugins (controller_plugin.h): one that cannot be loaded, lacks the entry point or
// was built for another ABI is refused with a message naming the file; one whose controller
// cannot be made or sends NaN or wrongly sized commands ends each episode `controller-error: ...`.
#include "ajar/robot/controller_plugin.h"

#include <gtest/gtest.h>

#include "ajar/config/world_file.h"
#include "ajar/sim/episode.h"
#include "test_worlds.h"

namespace ajar::sim {

using config::LoadWorldFile;
using config::WorldSpec;
using robot::ControllerFactory;
using robot::LoadControllerPlugin;
using robot::LoadControllerPluginOrFailing;
using robot::kControllerPluginAbiVersion;

namespace {

const WorldSpec& Kitchen() {
  static const WorldSpec world = LoadWorldFile(testing::KitchenWorldPath());
  return world;
}

EpisodeResult RunPlugin(const std::string& path) {
  EpisodeOptions options;
  options.custom_controller = LoadControllerPlugin(path);
  return RunEpisode(Kitchen(), *Kitchen().FindMechanism("drawer"), options);
}

std::string LoadError(const std::string& path) {
  try {
    LoadControllerPlugin(path);
  } catch (const ConfigError& error) {
    return error.what();
  }
  return "(loaded)";
}

TEST(ControllerPluginTest, AGoodPluginRunsAndItsLibraryOutlivesTheFactory) {
  ControllerFactory factory = LoadControllerPlugin(AJAR_TEST_PLUGIN_HOLD);
  EXPECT_EQ(factory.name, "hold");
  EXPECT_EQ(factory.force_limit_N, 25.0);
  EpisodeOptions options;
  options.custom_controller = std::move(factory);
  const EpisodeResult result = RunEpisode(Kitchen(), *Kitchen().FindMechanism("drawer"), options);
  EXPECT_EQ(result.controller, "hold");
  EXPECT_EQ(result.reason, "time-limit");
}

TEST(ControllerPluginTest, NanAndWronglySizedCommandsEndTheEpisode) {
  const EpisodeResult nan = RunPlugin(AJAR_TEST_PLUGIN_NAN);
  EXPECT_EQ(nan.reason, "controller-error: non-finite joint command");
  EXPECT_EQ(nan.steps, 4);
  EXPECT_EQ(RunPlugin(AJAR_TEST_PLUGIN_WRONG_SIZE).reason,
            "controller-error: joint set-point command of the wrong size (q_d_rad)");
}

TEST(ControllerPluginTest, ACreateThatThrowsEndsTheEpisode) {
  EXPECT_EQ(RunPlugin(AJAR_TEST_PLUGIN_THROWING_CREATE).reason,
            "controller-error: make threw: plugin 'hold' made no controller: this plugin refuses "
            "every robot");
}

TEST(ControllerPluginTest, AMissingFileIsRefusedByName) {
  const std::string error = LoadError("/nonexistent/libmy_controller.so");
  EXPECT_EQ(error.rfind("controller plugin '/nonexistent/libmy_controller.so': cannot be loaded: ", 0), 0u)
      << error;
}

TEST(ControllerPluginTest, ALibraryWithoutTheEntryPointIsRefused) {
  const std::string error = LoadError(AJAR_TEST_PLUGIN_NO_ENTRY_POINT);
  EXPECT_NE(error.find("has no entry point ajar_controller_plugin_v1"), std::string::npos) << error;
}

TEST(ControllerPluginTest, AnotherAbiVersionIsRefused) {
  EXPECT_EQ(LoadError(AJAR_TEST_PLUGIN_WRONG_ABI),
            std::string("controller plugin '") + AJAR_TEST_PLUGIN_WRONG_ABI +
                "': built for controller plugin ABI version " +
                std::to_string(kControllerPluginAbiVersion + 1) + ", this ajar loads version " +
                std::to_string(kControllerPluginAbiVersion) + ": rebuild it against these headers");
}

// Issue 9: a plugin that cannot be used fails the episode with the reason, it does not stop the run.
TEST(ControllerPluginTest, OneThatCannotBeUsedFailsItsEpisodesWithTheReason) {
  std::string load_error;
  EpisodeOptions options;
  options.custom_controller = LoadControllerPluginOrFailing(AJAR_TEST_PLUGIN_WRONG_ABI, &load_error);
  EXPECT_EQ(load_error, LoadError(AJAR_TEST_PLUGIN_WRONG_ABI));
  EXPECT_EQ(options.custom_controller->name, std::string("plugin:") + AJAR_TEST_PLUGIN_WRONG_ABI);
  const EpisodeResult r = RunEpisode(Kitchen(), *Kitchen().FindMechanism("drawer"), options);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.reason, "controller-error: make threw: " + load_error);
  EXPECT_EQ(r.steps, 0);
  const ControllerFactory loaded = LoadControllerPluginOrFailing(AJAR_TEST_PLUGIN_HOLD, &load_error);
  EXPECT_EQ(load_error, "");
  EXPECT_EQ(loaded.name, "hold");
}

}  // namespace
}  // namespace ajar::sim
