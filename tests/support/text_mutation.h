#pragma once
// A seeded text mutation for the fuzz tests of ajar's readers (tests/config/parser_fuzz_test.cpp,
// tests/bench/input_fuzz_test.cpp).
#include <cstddef>
#include <iterator>
#include <random>
#include <string>

namespace ajar::test_support {

// One random edit of the kinds that break YAML and values: delete, insert or replace a character
// with one from a hostile alphabet, duplicate or drop a line, or replace a number by an extreme.
inline std::string Mutate(std::string text, std::mt19937_64* rng) {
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

}  // namespace ajar::test_support
