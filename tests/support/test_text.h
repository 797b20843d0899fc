#pragma once
// Text and file helpers for tests of readers, their error messages and the commands' output files.
#include <gtest/gtest.h>

#include <array>
#include <utility>
#include <filesystem>
#include <fstream>
#include <string>

namespace ajar::test_support {

/// gmock's HasSubstr without the gmock dependency.
inline ::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << text << "' does not contain '" << part << "'";
}

/// `text` with the first occurrence of `from` replaced by `to`; a test failure if there is none.
inline std::string ReplaceFirst(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

/// A copy of the world file `world_path` without its robot.home_deg line (the robot has no home
/// to start from), written to `dir`/no_home.yaml with its `params:` and robot `urdf:` paths made
/// absolute; returns the copy's path.
inline std::string WriteWorldWithoutHome(const std::string& world_path, const std::filesystem::path& dir) {
  std::ifstream in(world_path);
  const std::string folder = std::filesystem::path(world_path).parent_path().string() + "/";
  std::string text, line;
  while (std::getline(in, line)) {
    if (line.find("home_deg:") != std::string::npos) continue;
    for (const char* key : {"params: ", "urdf: "}) {
      const std::size_t at = line.find(key);
      if (at != std::string::npos && line[at + std::string(key).size()] != '/')
        line.insert(at + std::string(key).size(), folder);
    }
    text += line + "\n";
  }
  const std::filesystem::path path = dir / "no_home.yaml";
  std::ofstream(path) << text;
  return path.string();
}

/// Whether `path` is a PNG file with more than a header in it (the figure commands' output).
inline bool IsPng(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::array<char, 4> magic{};
  in.read(magic.data(), magic.size());
  return in && std::string(magic.data(), 4) == "\x89PNG" && std::filesystem::file_size(path) > 1000;
}

/// A PNG's width and height in pixels (its IHDR chunk); {0, 0} for a file that is not a PNG.
inline std::pair<int, int> PngSize(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::array<unsigned char, 24> head{};
  in.read(reinterpret_cast<char*>(head.data()), head.size());
  if (!in || head[0] != 0x89 || head[1] != 'P') return {0, 0};
  const auto be32 = [&head](int at) {
    return (head[at] << 24) | (head[at + 1] << 16) | (head[at + 2] << 8) | head[at + 3];
  };
  return {be32(16), be32(20)};
}

}  // namespace ajar::test_support
