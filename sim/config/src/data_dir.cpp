// Compiled into the shared library ajar_data alone: it finds the installation it belongs to from
// its own file's path (dladdr), which a static library linked into someone's program cannot.
#include "ajar/config/data_dir.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <system_error>

#include "ajar/controller/config_error.h"

namespace ajar::config {
namespace {

namespace fs = std::filesystem;

bool HoldsData(const fs::path& dir) {
  std::error_code error;
  return fs::is_directory(dir / "robots", error);
}

std::string Normal(const fs::path& dir) {
  std::error_code error;
  const fs::path absolute = fs::weakly_canonical(dir, error);
  return (error ? dir : absolute).lexically_normal().string();
}

// The folder of the file this function was loaded from (libajar_data.so), or empty.
fs::path OwnLibraryDir() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<const void*>(&OwnLibraryDir), &info) == 0 ||
      info.dli_fname == nullptr)
    return {};
  return fs::path(info.dli_fname).parent_path();
}

}  // namespace

std::string DataDir() {
  if (const char* env = std::getenv(kDataDirEnvVar); env != nullptr) {
    if (!HoldsData(env))
      throw ConfigError(
          std::string(kDataDirEnvVar) + "='" + env +
          "' holds no robots/ folder: expected ajar's data folder (<prefix>/share/ajar "
          "or the source tree's worlds/)");
    return Normal(env);
  }
  std::string tried;
  if (const fs::path lib_dir = OwnLibraryDir(); !lib_dir.empty()) {
    const fs::path installed = lib_dir / AJAR_DATA_DIR_FROM_LIBDIR;
    if (HoldsData(installed)) return Normal(installed);
    tried += "'" + Normal(installed) + "' (beside " + lib_dir.string() + "), ";
  }
  const fs::path source = AJAR_SOURCE_DATA_DIR;
  if (HoldsData(source)) return Normal(source);
  tried += "'" + source.string() + "' (the source tree)";
  throw ConfigError("cannot find ajar's data folder (robots/, params/...): tried " + tried +
                    "; set " + kDataDirEnvVar + " to it");
}

}  // namespace ajar::config
