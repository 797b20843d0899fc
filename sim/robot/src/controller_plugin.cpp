#include "ajar/robot/controller_plugin.h"

#include <dlfcn.h>

#include <memory>
#include <stdexcept>

#include "ajar/controller/config_error.h"

namespace ajar::robot {
namespace {

// A plugin's controller as the episode holds it: destroyed by the plugin's own destroy(), and
// holding the library loaded until then.
class PluginController final : public RobotController {
 public:
  PluginController(RobotController* controller, const AjarControllerPluginV1* plugin,
                   std::shared_ptr<void> library)
      : controller_(controller), plugin_(plugin), library_(std::move(library)) {}
  ~PluginController() override { plugin_->destroy(controller_); }
  PluginController(const PluginController&) = delete;
  PluginController& operator=(const PluginController&) = delete;

  void Start(const RobotState& state, const TaskHint& hint) override {
    controller_->Start(state, hint);
  }
  void Update(const RobotState& state, RobotCommand* command) noexcept override {
    controller_->Update(state, command);
  }
  const ControllerTelemetry& telemetry() const override { return controller_->telemetry(); }

 private:
  RobotController* controller_;
  const AjarControllerPluginV1* plugin_;
  std::shared_ptr<void> library_;
};

std::string DlError() {
  const char* error = dlerror();
  return error != nullptr ? error : "unknown error";
}

}  // namespace

ControllerFactory LoadControllerPlugin(const std::string& path) {
  const std::string where = "controller plugin '" + path + "': ";
  // RTLD_LOCAL: two plugins' symbols never mix; RTLD_NOW: a missing symbol fails here, not later.
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) throw ConfigError(where + "cannot be loaded: " + DlError());
  std::shared_ptr<void> library(handle, [](void* h) { dlclose(h); });
  dlerror();  // clear
  void* symbol = dlsym(handle, AJAR_CONTROLLER_PLUGIN_ENTRY_POINT);
  if (symbol == nullptr)
    throw ConfigError(where + "has no entry point " AJAR_CONTROLLER_PLUGIN_ENTRY_POINT
                      " (extern \"C\", see ajar/robot/controller_plugin.h): " + DlError());
  const auto entry = reinterpret_cast<AjarControllerPluginEntryV1>(symbol);
  const AjarControllerPluginV1* plugin = entry();
  if (plugin == nullptr)
    throw ConfigError(where + AJAR_CONTROLLER_PLUGIN_ENTRY_POINT " returned null");
  if (plugin->abi_version != kControllerPluginAbiVersion)
    throw ConfigError(where + "built for controller plugin ABI version " +
                      std::to_string(plugin->abi_version) + ", this ajar loads version " +
                      std::to_string(kControllerPluginAbiVersion) +
                      ": rebuild it against these headers");
  if (plugin->name == nullptr || plugin->name[0] == '\0')
    throw ConfigError(where + "names no controller (name is empty)");
  if (plugin->create == nullptr || plugin->destroy == nullptr)
    throw ConfigError(where + "lacks its create or destroy function");

  ControllerFactory factory;
  factory.name = plugin->name;
  if (!std::isnan(plugin->force_limit_N)) factory.force_limit_N = plugin->force_limit_N;
  factory.make = [plugin,
                  library](const ControllerContext& context) -> std::unique_ptr<RobotController> {
    const char* error = nullptr;
    RobotController* controller = plugin->create(&context, &error);
    if (controller == nullptr)
      throw std::runtime_error(std::string("plugin '") + plugin->name + "' made no controller: " +
                               (error != nullptr ? error : "no reason given"));
    return std::make_unique<PluginController>(controller, plugin, library);
  };
  return factory;
}

ControllerFactory LoadControllerPluginOrFailing(const std::string& path, std::string* load_error) {
  try {
    ControllerFactory factory = LoadControllerPlugin(path);
    *load_error = "";
    return factory;
  } catch (const ConfigError& error) {
    *load_error = error.what();
  }
  ControllerFactory failing;
  failing.name = "plugin:" + path;
  failing.make = [reason =
                      *load_error](const ControllerContext&) -> std::unique_ptr<RobotController> {
    throw std::runtime_error(reason);
  };
  return failing;
}

}  // namespace ajar::robot
