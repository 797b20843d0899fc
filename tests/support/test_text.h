#pragma once
// Text helpers for tests of readers and their error messages.
#include <gtest/gtest.h>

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

}  // namespace ajar::test_support
