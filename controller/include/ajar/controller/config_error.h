#pragma once
// ajar's one error type for unusable input, thrown by every layer (so it lives here, in the bottom
// one): a world, parameter or suite file, an option, a data folder, a robot description, a
// parameter struct handed to a constructor.
//
// One way of validating: a plain parameter struct checks itself once with its Validate(), which
// returns the first ConfigProblem (where in the struct, what came, what was expected) or nothing.
// The file readers call it where they read the struct, so that the problem is reported at the
// file's line and field; the constructors that take the struct call it too and throw the
// ConfigError built from the same problem.
#include <initializer_list>
#include <iosfwd>
#include <optional>
#include <stdexcept>
#include <string>

namespace ajar {

/// What is wrong with one value of a parameter struct or a file.
struct ConfigProblem {
  /// Where: a dotted path within the struct (or file) checked, "force_limit.band_N",
  /// "limits.upper[2]"; empty for the whole of it.
  std::string field;
  /// What came, as text ("-1", "nan", "3 entries"); empty when nothing came (a missing field).
  std::string value;
  /// What was expected ("a finite value > 0", "in [0, 1]", "1 to 7 entries").
  std::string expected;
  /// The sentence that says it, when "expected <expected>, got <value>" does not say it well.
  std::string what;

  /// `what`, or "expected <expected>, got <value>" ("got nothing" without a value).
  std::string Message() const;
  /// The same problem one level down: its field prefixed with `prefix` and a dot.
  ConfigProblem Within(const std::string& prefix) const;
  bool operator==(const ConfigProblem& other) const = default;
};

/// A struct's validation: its first problem, or nothing when it is usable.
using ConfigCheck = std::optional<ConfigProblem>;

std::ostream& operator<<(std::ostream& out, const ConfigProblem& problem);

/// Unusable input. what() names the file (or the component that was handed the struct), the line
/// and field where there are some, and what was wrong: "<file>:<line>: field 'a.b': <message>";
/// the parts are there one by one for a caller that wants them.
class ConfigError : public std::runtime_error {
 public:
  /// Input that no file, line or field locates (an option, a data folder, two files together).
  explicit ConfigError(const std::string& message);
  /// `problem` at `file` (a path, a source name or the component handed a struct; may be empty)
  /// and `line` (1-based; 0: none): "<file>:<line>: field '<field>': <problem.Message()>".
  ConfigError(std::string file, int line, ConfigProblem problem);

  const std::string& file() const { return file_; }
  int line() const { return line_; }                    ///< 1-based; 0: no line
  const std::string& field() const { return problem_.field; }
  const std::string& value() const { return problem_.value; }
  const std::string& expected() const { return problem_.expected; }
  /// what() without its "<file>:<line>: " location: "field 'a.b': ...".
  const std::string& message() const { return message_; }
  const ConfigProblem& problem() const { return problem_; }

 private:
  std::string file_;
  int line_ = 0;
  ConfigProblem problem_;
  std::string message_;
};

/// The first problem of `checks` (each a ConfigCheck), in their order; nothing when all passed.
ConfigCheck FirstProblem(std::initializer_list<ConfigCheck> checks);
/// `check`'s problem one level down (ConfigProblem::Within), or nothing.
ConfigCheck Within(const std::string& prefix, ConfigCheck check);
/// Throws ConfigError(component, 0, problem) when `check` holds one: what a constructor does with
/// its parameter struct's Validate().
void ThrowIfInvalid(const std::string& component, const ConfigCheck& check);

/// A number as a problem's value: "0.001", "-1", "nan", "inf" (ostream's shortest default form).
std::string FormatValue(double value);
/// value finite and > 0 ("a finite value > 0"), else the problem at `field`.
ConfigCheck CheckPositive(const std::string& field, double value);
/// value finite and >= 0 ("a finite value >= 0"), else the problem at `field`.
ConfigCheck CheckNonNegative(const std::string& field, double value);
/// value >= min ("an integer >= <min>"), else the problem at `field`.
ConfigCheck CheckAtLeast(const std::string& field, int value, int min);

}  // namespace ajar
