// A seeded mutation fuzzer for the world and parameter readers (issue 7, "Bad input"): every
// mutation of the shipped files either loads or is rejected with a ConfigError (or a ModelError
// for a robot or mechanism URDF) whose message names the file; nothing else escapes, nothing
// crashes or hangs. The budget is fixed (kMutations per file) so the test's time is too.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "ajar/config/world_file.h"
#include "ajar/geometry/kinematic_chain.h"
#include "test_worlds.h"

namespace ajar::config {

namespace {

constexpr int kMutations = 300;

std::string Read(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// One random edit of the kinds that break YAML and values: delete, insert or replace a character
// with one from a hostile alphabet, duplicate or drop a line, or replace a number by an extreme.
std::string Mutate(std::string text, std::mt19937_64* rng) {
  static const std::string kAlphabet = ":-[]{},#&*!|>'\"%@` \t\n0123456789.eE+nainf";
  static const char* kNumbers[] = {"-1", "0", "1e308", "-1e308", ".nan", ".inf", "-.inf", "1e-320",
                                   "99999999999999999999", "0x10", "[]", "{}", "~", "''"};
  std::uniform_int_distribution<int> kind(0, 5);
  if (text.empty()) return "x";
  std::uniform_int_distribution<std::size_t> at(0, text.size() - 1);
  std::uniform_int_distribution<std::size_t> letter(0, kAlphabet.size() - 1);
  const std::size_t i = at(*rng);
  switch (kind(*rng)) {
    case 0: text.erase(i, 1); break;
    case 1: text.insert(i, 1, kAlphabet[letter(*rng)]); break;
    case 2: text[i] = kAlphabet[letter(*rng)]; break;
    case 3: {  // duplicate the line holding i
      const std::size_t begin = text.rfind('\n', i) == std::string::npos ? 0 : text.rfind('\n', i) + 1;
      const std::size_t end = text.find('\n', i) == std::string::npos ? text.size() : text.find('\n', i);
      text.insert(end, "\n" + text.substr(begin, end - begin));
      break;
    }
    case 4: {  // drop the line holding i
      const std::size_t begin = text.rfind('\n', i) == std::string::npos ? 0 : text.rfind('\n', i) + 1;
      const std::size_t end = text.find('\n', i) == std::string::npos ? text.size() : text.find('\n', i);
      text.erase(begin, end - begin);
      break;
    }
    default: {  // a number near i becomes an extreme
      const std::size_t digit = text.find_first_of("0123456789", i);
      if (digit == std::string::npos) break;
      std::size_t end = digit;
      while (end < text.size() && std::string("0123456789.-e").find(text[end]) != std::string::npos) ++end;
      std::uniform_int_distribution<std::size_t> which(0, std::size(kNumbers) - 1);
      text.replace(digit, end - digit, kNumbers[which(*rng)]);
    }
  }
  return text;
}

// Mutates `relative` (a shipped file) kMutations times; each mutant is written beside a copy of
// the worlds folder's files it refers to, loaded with `load`, and must load or fail cleanly.
void Fuzz(const std::string& relative, std::uint64_t seed,
          const std::function<void(const std::string&)>& load) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("ajar_fuzz_" + std::to_string(seed));
  std::filesystem::remove_all(dir);
  std::filesystem::copy(sim::testing::SourcePath("worlds"), dir, std::filesystem::copy_options::recursive);
  const std::filesystem::path target = dir / std::filesystem::path(relative).lexically_relative("worlds");
  const std::string original = Read(sim::testing::SourcePath(relative));
  std::mt19937_64 rng(seed);
  int rejected = 0;
  for (int k = 0; k < kMutations; ++k) {
    std::string text = original;
    const int edits = 1 + static_cast<int>(rng() % 3);
    for (int e = 0; e < edits; ++e) text = Mutate(text, &rng);
    std::ofstream(target) << text;
    const auto start = std::chrono::steady_clock::now();
    try {
      load(target.string());
    } catch (const geometry::ModelError& e) {  // a ConfigError too: caught first
      ++rejected;
      EXPECT_NE(std::string(e.what()).find(".urdf"), std::string::npos) << e.what();
    } catch (const ConfigError& e) {
      ++rejected;
      EXPECT_NE(std::string(e.what()).find(".yaml"), std::string::npos) << e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << relative << " mutant " << k << " escaped as " << typeid(e).name() << ": "
                    << e.what() << "\n--- mutant ---\n" << text;
    }
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 2.0)
        << relative << " mutant " << k << " took too long";
  }
  EXPECT_GT(rejected, kMutations / 4);  // the mutations do bite
  std::filesystem::remove_all(dir);
}

TEST(ParserFuzzTest, KitchenWorld) {
  Fuzz("worlds/kitchen.yaml", 1, [](const std::string& path) { LoadWorldFile(path); });
}

TEST(ParserFuzzTest, MobileWorld) {
  Fuzz("worlds/mobile.yaml", 2, [](const std::string& path) { LoadWorldFile(path); });
}

TEST(ParserFuzzTest, ParameterFile) {
  Fuzz("worlds/params/default.yaml", 3, [](const std::string& path) { LoadParamsFile(path); });
}

TEST(ParserFuzzTest, FaultsFile) {
  Fuzz("worlds/faults/realistic.yaml", 4, [](const std::string& path) { LoadFaultsFile(path); });
}

TEST(ParserFuzzTest, MechanismSideFile) {
  Fuzz("worlds/furniture/cabinet_door.yaml", 5, [](const std::string& path) {
    LoadWorldFile(std::filesystem::path(path).parent_path().parent_path().string() + "/kitchen.yaml");
  });
}

}  // namespace
}  // namespace ajar::config
