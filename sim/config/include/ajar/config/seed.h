#pragma once
// A seed as files and options write it (suite files' seeds, `ajar run --seed`, trace headers).
#include <cstdint>
#include <optional>
#include <string>

namespace ajar::config {

/// Decimal digits, 0 to 2^64 - 1 (18446744073709551615), nothing else (no sign, no space);
/// nullopt otherwise.
std::optional<std::uint64_t> ParseSeed(const std::string& text);

}  // namespace ajar::config
