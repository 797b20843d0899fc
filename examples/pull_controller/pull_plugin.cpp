// The pull controller as a plugin: `ajar bench --controller-plugin libpull_controller_plugin.so`.
#include <limits>

#include "ajar/robot/controller_plugin.h"
#include "pull_controller.h"

AJAR_CONTROLLER_PLUGIN(pull_example::PullController, "pull",
                       std::numeric_limits<double>::quiet_NaN())
