#pragma once
// A controller in a shared library, for `ajar run|bench --controller-plugin lib.so`. The library
// exports one C entry point,
//
//   extern "C" const AjarControllerPluginV1* ajar_controller_plugin_v1(void);
//
// returning a static description: the ABI version it was built against, the controller's name,
// the force limit it keeps (NaN: none stated) and a create/destroy pair. AJAR_CONTROLLER_PLUGIN
// below writes it for a class constructible from a ControllerContext:
//
//   AJAR_CONTROLLER_PLUGIN(MyPull, "my_pull", 30.0)
//
// The structs crossing the boundary (ControllerContext, RobotState, RobotCommand,
// ControllerTelemetry) are C++: build the plugin with the same compiler, standard library and
// ajar headers (the same kControllerPluginAbiVersion) as the program that loads it. The version
// is bumped whenever one of those structs or RobotController changes.
//
// create() runs at set-up and may allocate or throw (the macro turns an exception into nullptr:
// the episode ends `controller-error: ...`); the controller's Update() keeps the real-time
// contract of robot_controller.h.
#include <cmath>
#include <exception>
#include <string>

#include "ajar/robot/controller_context.h"

namespace ajar::robot {

// 2: ControllerContext::world_model, ControllerTelemetry::min_obstacle_distance_m and
// active_obstacles.
inline constexpr int kControllerPluginAbiVersion = 2;

}  // namespace ajar::robot

extern "C" {

/// What a plugin's entry point returns (a pointer to static storage, never freed).
struct AjarControllerPluginV1 {
  int abi_version;       ///< the plugin's ajar::robot::kControllerPluginAbiVersion
  const char* name;      ///< the controller's name (ControllerFactory::name), not empty
  double force_limit_N;  ///< ControllerFactory::force_limit_N; NaN: none stated
  /// A new controller for one episode, or nullptr when it cannot be made (then `error`, if not
  /// null, points to a message in the plugin's storage, valid until the thread's next create call).
  ajar::robot::RobotController* (*create)(const ajar::robot::ControllerContext* context,
                                          const char** error);
  void (*destroy)(ajar::robot::RobotController* controller);  ///< frees what create made
};

/// The entry point's name and type.
#define AJAR_CONTROLLER_PLUGIN_ENTRY_POINT "ajar_controller_plugin_v1"
typedef const AjarControllerPluginV1* (*AjarControllerPluginEntryV1)(void);

}  // extern "C"

/// Defines the entry point for `Class`, a RobotController constructible from a
/// `const ajar::robot::ControllerContext&`, named `name` (a string literal) with force limit
/// `force_limit_N` (NaN: none). Use once per shared library, at namespace scope.
#define AJAR_CONTROLLER_PLUGIN(Class, name, force_limit_N)                        \
  extern "C" __attribute__((visibility("default"))) const AjarControllerPluginV1* \
  ajar_controller_plugin_v1(void) {                                               \
    static const AjarControllerPluginV1 plugin{                                   \
        ajar::robot::kControllerPluginAbiVersion, name, force_limit_N,            \
        [](const ajar::robot::ControllerContext* context,                         \
           const char** error) -> ajar::robot::RobotController* {                 \
          thread_local std::string message;                                       \
          try {                                                                   \
            return new Class(*context);                                           \
          } catch (const std::exception& e) {                                     \
            message = e.what();                                                   \
          } catch (...) {                                                         \
            message = "a non-standard exception";                                 \
          }                                                                       \
          if (error != nullptr) *error = message.c_str();                         \
          return nullptr;                                                         \
        },                                                                        \
        [](ajar::robot::RobotController* controller) { delete controller; }};     \
    return &plugin;                                                               \
  }

namespace ajar::robot {

/// Loads the controller plugin at `path` (dlopen) and returns its factory; the library stays
/// loaded while the factory or a controller it made lives. Throws ConfigError naming the file when
/// it cannot be loaded, lacks the entry point, was built for another ABI version, or describes no
/// usable controller (no name, no create or destroy). A create() that fails makes the factory's
/// make throw std::runtime_error with the plugin's message (the episode: `controller-error: ...`).
ControllerFactory LoadControllerPlugin(const std::string& path);

/// LoadControllerPlugin, but a plugin that cannot be used fails its episodes instead of the run
/// (issue 9: never a crash of the sweep): the factory returned then is named "plugin:<path>" and
/// its make throws LoadControllerPlugin's reason, so every episode run with it ends
/// `controller-error: make threw: controller plugin '<path>': <reason>`. `*load_error` is set to
/// that reason ("" when the plugin loaded).
ControllerFactory LoadControllerPluginOrFailing(const std::string& path, std::string* load_error);

}  // namespace ajar::robot
