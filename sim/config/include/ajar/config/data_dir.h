#pragma once
// Where ajar's shipped data is: the robots (`robot.model: lwr4` resolves to <data dir>/robots/...),
// the parameter files, the fault sets and the example worlds. In the source tree that is worlds/;
// `cmake --install` copies it to <prefix>/share/ajar.
#include <string>

namespace ajar::config {

/// The environment variable that names the data folder explicitly.
inline constexpr const char* kDataDirEnvVar = "AJAR_DATA_DIR";

/// The data folder (absolute, no trailing slash), looked up in this order:
///   1. $AJAR_DATA_DIR when it is set (it must hold robots/: a set but wrong value is an error,
///      never passed over);
///   2. share/ajar of the installation this library belongs to (<libdir>/../share/ajar beside the
///      installed libajar_data.so, so a relocated install finds its own);
///   3. the source tree's worlds/ this library was built from (a build tree's ajar).
/// Throws ConfigError (world_file.h) naming every folder tried when none holds robots/.
std::string DataDir();

}  // namespace ajar::config
