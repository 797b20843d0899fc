#pragma once
// Paths to the shipped worlds, and variants of them written for a test.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

namespace ajar::sim::testing {

inline std::string SourcePath(const std::string& relative) {
  return std::string(AJAR_SOURCE_DIR) + "/" + relative;
}
inline std::string DefaultWorldPath() { return SourcePath("worlds/default.yaml"); }
inline std::string KitchenWorldPath() { return SourcePath("worlds/kitchen.yaml"); }
inline std::string MobileWorldPath() { return SourcePath("worlds/mobile.yaml"); }

/// Writes the shipped world `source` with `text` inserted after its first occurrence of `after`
/// (e.g. "furniture:\n") to `file_name` in the temporary directory, its relative paths (urdf,
/// params, side, scene) made absolute, and returns the new file's path. Throws std::runtime_error if
/// `after` is not in the world.
inline std::string WriteWorldWith(const std::string& source, const std::string& after,
                                  const std::string& text, const std::string& file_name) {
  std::ifstream in(source);
  std::string world((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = world.find(after);
  if (at == std::string::npos) throw std::runtime_error("'" + after + "' is not in " + source);
  world.insert(at + after.size(), text);
  for (const std::string key : {"urdf: ", "params: ", "side: ", "scene: "}) {
    for (auto k = world.find(key); k != std::string::npos; k = world.find(key, k + key.size()))
      if (world[k + key.size()] != '/') world.insert(k + key.size(), SourcePath("worlds") + "/");
  }
  const std::string path = (std::filesystem::temp_directory_path() / file_name).string();
  std::ofstream(path) << world;
  return path;
}

}  // namespace ajar::sim::testing
