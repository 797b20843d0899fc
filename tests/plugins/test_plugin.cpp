// Controller plugins for controller_plugin_test.cpp, one source built as several modules: each
// AJAR_TEST_PLUGIN_<KIND> definition makes a plugin that is good or bad in one way.
#include <csignal>
#include <limits>
#include <stdexcept>

#include "ajar/robot/controller_plugin.h"

namespace {

#if defined(AJAR_TEST_PLUGIN_THROWING_UPDATE)
// Out of line, so that the throw is not seen inside the noexcept Update(): the program must meet
// it at run time, as a plugin's own bug.
[[noreturn]] __attribute__((noinline)) void ThrowFromUpdate() {
  throw std::runtime_error("this plugin throws in Update()");
}
#endif

// Holds the start posture through joint set-points; the NAN and WRONG_SIZE variants spoil the
// command from the fifth cycle on; SEGV_UPDATE and THROWING_UPDATE crash on the first.
class HoldController final : public ajar::robot::RobotController {
 public:
  explicit HoldController(const ajar::robot::ControllerContext& context) {
#ifdef AJAR_TEST_PLUGIN_THROWING_CREATE
    throw std::runtime_error("this plugin refuses every robot");
#endif
    (void)context;
  }
  void Start(const ajar::robot::RobotState& state, const ajar::robot::TaskHint&) override {
    q_ = state.q;
    telemetry_.q_d = state.q;
  }
  void Update(const ajar::robot::RobotState&, ajar::robot::RobotCommand* command) noexcept override {
#if defined(AJAR_TEST_PLUGIN_SEGV_UPDATE)
    std::raise(SIGSEGV);  // on its first update, as a plugin's stray pointer would
#elif defined(AJAR_TEST_PLUGIN_THROWING_UPDATE)
    ThrowFromUpdate();  // out of a noexcept function: std::terminate
#endif
    command->mode = ajar::robot::CommandMode::kJointSetpoint;
    command->q_d_rad = q_;
    if (++cycle_ < 5) return;
#if defined(AJAR_TEST_PLUGIN_NAN)
    command->q_d_rad[0] = std::numeric_limits<double>::quiet_NaN();
#elif defined(AJAR_TEST_PLUGIN_WRONG_SIZE)
    command->q_d_rad.resize(3);
#endif
  }
  const ajar::robot::ControllerTelemetry& telemetry() const override { return telemetry_; }

 private:
  ajar::controller::VectorJ q_;
  int cycle_ = 0;
  ajar::robot::ControllerTelemetry telemetry_;
};

}  // namespace

#if defined(AJAR_TEST_PLUGIN_WRONG_ABI)
extern "C" __attribute__((visibility("default"))) const AjarControllerPluginV1*
ajar_controller_plugin_v1(void) {
  static const AjarControllerPluginV1 plugin{ajar::robot::kControllerPluginAbiVersion + 1, "future",
                                             0.0, nullptr, nullptr};
  return &plugin;
}
#elif defined(AJAR_TEST_PLUGIN_NO_ENTRY_POINT)
extern "C" __attribute__((visibility("default"))) int not_an_ajar_plugin(void) { return 1; }
#else
AJAR_CONTROLLER_PLUGIN(HoldController, "hold", 25.0)
#endif
