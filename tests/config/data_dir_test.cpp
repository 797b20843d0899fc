#include "ajar/config/data_dir.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "ajar/controller/config_error.h"
#include "test_worlds.h"

namespace ajar::config {

namespace {

// Sets AJAR_DATA_DIR for one test and restores it.
class DataDirTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (const char* old = std::getenv(kDataDirEnvVar)) old_ = old;
    unsetenv(kDataDirEnvVar);
  }
  void TearDown() override {
    if (old_) setenv(kDataDirEnvVar, old_->c_str(), 1);
    else unsetenv(kDataDirEnvVar);
  }
  std::optional<std::string> old_;
};

std::string Canonical(const std::string& path) { return std::filesystem::canonical(path).string(); }

TEST_F(DataDirTest, ABuildTreeFindsTheSourceTreesWorlds) {
  EXPECT_EQ(DataDir(), Canonical(sim::testing::SourcePath("worlds")));
}

TEST_F(DataDirTest, TheEnvironmentVariableComesFirst) {
  const std::string copy = Canonical(sim::testing::SourcePath("worlds/robots/.."));
  setenv(kDataDirEnvVar, (copy + "/").c_str(), 1);
  EXPECT_EQ(DataDir(), copy);
}

TEST_F(DataDirTest, AWrongEnvironmentVariableIsAnErrorNotPassedOver) {
  setenv(kDataDirEnvVar, "/nonexistent/ajar", 1);
  try {
    DataDir();
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& error) {
    EXPECT_STREQ(error.what(),
                 "AJAR_DATA_DIR='/nonexistent/ajar' holds no robots/ folder: expected ajar's data "
                 "folder (<prefix>/share/ajar or the source tree's worlds/)");
  }
}

}  // namespace
}  // namespace ajar::config
