#include "ajar/controller/config_error.h"

#include <cmath>
#include <ostream>
#include <sstream>

namespace ajar {

std::string ConfigProblem::Message() const {
  if (!what.empty()) return what;
  return "expected " + expected + ", got " + (value.empty() ? std::string("nothing") : value);
}

ConfigProblem ConfigProblem::Within(const std::string& prefix) const {
  ConfigProblem p = *this;
  p.field = field.empty() ? prefix : prefix + "." + field;
  return p;
}

std::ostream& operator<<(std::ostream& out, const ConfigProblem& problem) {
  return out << "{field '" << problem.field << "', value '" << problem.value << "', expected '"
             << problem.expected << "': " << problem.Message() << "}";
}

namespace {

std::string Located(const std::string& file, int line, const std::string& message) {
  std::string where = file;
  if (line > 0) where += ":" + std::to_string(line);
  return where.empty() ? message : where + ": " + message;
}

std::string FieldMessage(const ConfigProblem& problem) {
  const std::string message = problem.Message();
  return problem.field.empty() ? message : "field '" + problem.field + "': " + message;
}

}  // namespace

ConfigError::ConfigError(const std::string& message)
    : std::runtime_error(message), message_(message) {}

ConfigError::ConfigError(std::string file, int line, ConfigProblem problem)
    : std::runtime_error(Located(file, line, FieldMessage(problem))),
      file_(std::move(file)),
      line_(line),
      problem_(std::move(problem)),
      message_(FieldMessage(problem_)) {}

ConfigCheck FirstProblem(std::initializer_list<ConfigCheck> checks) {
  for (const ConfigCheck& check : checks)
    if (check) return check;
  return std::nullopt;
}

ConfigCheck Within(const std::string& prefix, ConfigCheck check) {
  if (!check) return check;
  return check->Within(prefix);
}

void ThrowIfInvalid(const std::string& component, const ConfigCheck& check) {
  if (check) throw ConfigError(component, 0, *check);
}

std::string FormatValue(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

ConfigCheck CheckPositive(const std::string& field, double value) {
  if (std::isfinite(value) && value > 0) return std::nullopt;
  return ConfigProblem{field, FormatValue(value), "a finite value > 0", ""};
}

ConfigCheck CheckNonNegative(const std::string& field, double value) {
  if (std::isfinite(value) && value >= 0) return std::nullopt;
  return ConfigProblem{field, FormatValue(value), "a finite value >= 0", ""};
}

ConfigCheck CheckAtLeast(const std::string& field, int value, int min) {
  if (value >= min) return std::nullopt;
  return ConfigProblem{field, std::to_string(value), "an integer >= " + std::to_string(min), ""};
}

}  // namespace ajar
