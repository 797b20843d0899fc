// Episodes in processes of their own (bench/episode_process.h, RunSweep's isolation): a controller
// that ends its process on its first update gives each episode a line `crashed: ...`, and the
// sweep goes on. The controllers crash at once, so no episode runs for long (the test runs under
// the sanitizers too: abort() and an exception, which they leave alone, unlike SIGSEGV).
#include <gtest/gtest.h>

#include <cstdlib>
#include <set>
#include <stdexcept>

#include "suite_files.h"
#include "suite_runner.h"
#include "summary.h"

namespace ajar::bench {
namespace {

using nlohmann::ordered_json;
using testing::TestDir;
using testing::WriteFile;

enum class Crash { kAbort, kThrow };

[[noreturn]] __attribute__((noinline)) void ThrowFromUpdate() {
  throw std::runtime_error("update failed on purpose");
}

class CrashingController final : public robot::RobotController {
 public:
  explicit CrashingController(Crash crash) : crash_(crash) {}
  void Start(const robot::RobotState&, const robot::TaskHint&) override {}
  void Update(const robot::RobotState&, robot::RobotCommand*) noexcept override {
    if (crash_ == Crash::kAbort) std::abort();
    ThrowFromUpdate();  // out of a noexcept function: std::terminate
  }
  const robot::ControllerTelemetry& telemetry() const override { return telemetry_; }

 private:
  Crash crash_;
  robot::ControllerTelemetry telemetry_;
};

// The reasons of the lines of tiny's four episodes swept in processes with a controller that
// crashes so; each id must come once.
std::vector<std::string> CrashReasons(Crash crash) {
  const std::filesystem::path dir = TestDir();
  Suite suite = LoadSuite(WriteFile(dir / "tiny.yaml", testing::TinySuite()));
  UseController(&suite, robot::ControllerFactory{"crash", 25.0, [crash](const robot::ControllerContext&) {
                  return std::make_unique<CrashingController>(crash);
                }});
  const std::string path = (dir / "out.jsonl").string();
  std::FILE* out = std::fopen(path.c_str(), "wb");
  EXPECT_NE(out, nullptr);
  SweepOptions options;
  options.jobs = 2;
  options.isolate = true;
  const SweepStats stats = RunSweep(suite, {0, 1, 2, 3}, options, out, nullptr);
  std::fclose(out);
  EXPECT_EQ(stats.episodes, 4);
  EXPECT_EQ(stats.crashed, 4);
  std::vector<std::string> reasons;
  std::set<long> ids;
  for (const ordered_json& r : ReadJsonLines(path).records) {
    ids.insert(r["id"].get<long>());
    EXPECT_FALSE(r["success"].get<bool>());
    EXPECT_EQ(r["controller"], "crash");
    EXPECT_EQ(r["suite_hash"], suite.hash);
    reasons.push_back(r["reason"].get<std::string>());
  }
  EXPECT_EQ(ids, (std::set<long>{0, 1, 2, 3}));
  return reasons;
}

TEST(EpisodeProcessTest, AnAbortIsALineCrashedWithTheSignalsName) {
  EXPECT_EQ(CrashReasons(Crash::kAbort), std::vector<std::string>(4, "crashed: SIGABRT"));
}

TEST(EpisodeProcessTest, AnExceptionOutOfANoexceptUpdateIsALineWithItsText) {
  EXPECT_EQ(CrashReasons(Crash::kThrow),
            std::vector<std::string>(4, "crashed: uncaught exception: update failed on purpose"));
}

TEST(EpisodeProcessTest, SignalsHaveTheirNames) {
  EXPECT_EQ(SignalName(SIGSEGV), "SIGSEGV");
  EXPECT_EQ(SignalName(SIGKILL), "SIGKILL");
  EXPECT_EQ(SignalName(SIGTERM), "SIGTERM");
}

}  // namespace
}  // namespace ajar::bench
