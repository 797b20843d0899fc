#pragma once
// Paths to the shipped worlds, for tests.
#include <string>

namespace ajar::sim::testing {

inline std::string SourcePath(const std::string& relative) {
  return std::string(AJAR_SOURCE_DIR) + "/" + relative;
}
inline std::string DefaultWorldPath() { return SourcePath("worlds/default.yaml"); }
inline std::string KitchenWorldPath() { return SourcePath("worlds/kitchen.yaml"); }
inline std::string MobileWorldPath() { return SourcePath("worlds/mobile.yaml"); }

}  // namespace ajar::sim::testing
