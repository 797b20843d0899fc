#pragma once
// What the replay's source files share (private to bench/replay*.cpp).
#include <string>

namespace ajar::bench::internal {

/// `text` as a double (an empty field: NaN); false if it is not a number.
bool ParseDouble(const std::string& text, double* value);

}  // namespace ajar::bench::internal
