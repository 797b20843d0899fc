#pragma once
// What every `ajar` subcommand keeps to. Exit codes: 0 it ran (a failed episode is a result, not
// an error), 1 an input file could not be used or an output could not be written, 2 a bad command
// line; a message names the flag or the file and the value.
#include <array>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>

#include "ajar/config/world_spec.h"

namespace ajar::bench {

inline constexpr int kExitInputError = 1;
inline constexpr int kExitUsage = 2;

/// What to say when `world` has no mechanism `name`: "world W has no mechanism 'N' (see: ajar
/// list --world W)".
inline std::string NoSuchMechanism(const std::string& world_path, const std::string& name) {
  return "world " + world_path + " has no mechanism '" + name + "' (see: ajar list --world " +
         world_path + ")";
}

/// The index of the mechanism a `--mechanism NAME` option names in `world` (read from
/// `world_path`): the world's first for an empty name; nullopt, having said so on stderr after
/// `command` ("ajar run"), when the world has none of that name (a usage error, kExitUsage).
inline std::optional<int> MechanismIndex(const config::WorldSpec& world,
                                         const std::string& world_path, const std::string& name,
                                         const char* command) {
  if (name.empty()) return 0;
  const std::optional<int> found = world.FindMechanism(name);
  if (!found) std::cerr << command << ": " << NoSuchMechanism(world_path, name) << "\n";
  return found;
}

/// `value` printed with a printf `format` for one double ("%g", "%.3f"), for messages and tables.
inline std::string Formatted(const char* format, double value) {
  std::array<char, 64> buffer;
  std::snprintf(buffer.data(), buffer.size(), format, value);
  return buffer.data();
}

}  // namespace ajar::bench
