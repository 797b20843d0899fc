// `ajar replay`'s input: a trace of `ajar run --trace` and the world it was recorded in (replay.h).
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <sstream>

#include "ajar/config/world_file.h"
#include "ajar/scenario/random_mechanism.h"
#include "cli_conventions.h"
#include "replay.h"
#include "replay_internal.h"

namespace ajar::bench {
namespace internal {

bool ParseDouble(const std::string& text, double* value) {
  if (text.empty()) {
    *value = std::nan("");
    return true;
  }
  errno = 0;
  char* end = nullptr;
  *value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && errno != ERANGE;
}

}  // namespace internal

namespace {

using internal::ParseDouble;

std::string Trimmed(const std::string& s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  const auto last = s.find_last_not_of(" \t");
  return s.substr(first, last - first + 1);
}

}  // namespace

int Trace::Column(const std::string& name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  if (it == columns.end())
    throw ReplayError(
        "not a trace of `ajar run --trace` (ajar/sim/trace_writer.h): it lacks the column " + name);
  return static_cast<int>(it - columns.begin());
}

const std::string& Trace::Meta(const std::string& key) const {
  const auto it = meta.find(key);
  if (it == meta.end())
    throw ReplayError(
        "it lacks the '# " + key +
        ": ...' line (a trace of `ajar run --trace`, ajar/sim/trace_writer.h, has one)");
  return it->second;
}

Trace ReadTrace(std::istream& in, const std::string& source_name) {
  Trace trace;
  std::string line;
  int line_number = 0;
  std::vector<std::string> fields;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (line.front() == '#') {
      const auto colon = line.find(':');
      if (colon == std::string::npos) continue;  // a comment, not metadata
      trace.meta[Trimmed(line.substr(1, colon - 1))] = Trimmed(line.substr(colon + 1));
      continue;
    }
    fields.clear();
    std::stringstream split(line);
    std::string field;
    while (std::getline(split, field, ',')) fields.push_back(field);
    if (!line.empty() && line.back() == ',') fields.emplace_back();
    if (trace.columns.empty()) {
      trace.columns = fields;
      continue;
    }
    // TraceWriter ends every row with a newline: a last line without one is what a run killed
    // mid-write leaves (its last number may be cut short too). The trace up to it is still the
    // episode's, so the line is dropped (and said), not an error.
    if (in.eof()) {
      trace.dropped_torn_last_row = true;
      break;
    }
    if (fields.size() != trace.columns.size())
      throw ReplayError(source_name + ": line " + std::to_string(line_number) + ": expected " +
                        std::to_string(trace.columns.size()) + " fields (the header row's), got " +
                        std::to_string(fields.size()));
    std::vector<double> row(fields.size());
    for (std::size_t i = 0; i < fields.size(); ++i) {
      if (!ParseDouble(fields[i], &row[i]))
        throw ReplayError(source_name + ": line " + std::to_string(line_number) + ": field " +
                          std::to_string(i + 1) + " ('" + trace.columns[i] +
                          "'): expected a number, got '" + fields[i] + "'");
    }
    trace.rows.push_back(std::move(row));
  }
  if (trace.columns.empty())
    throw ReplayError(source_name + ": has no header row: not a trace of `ajar run --trace`");
  if (trace.rows.empty())
    throw ReplayError(source_name + ": has no rows (the episode took no step)");
  return trace;
}

ReplayWorld LoadReplayWorld(const Trace& trace) {
  ReplayWorld out;
  const std::string& world_path = trace.Meta("world");
  const auto params = trace.meta.find("params");
  // A trace written before the '# params' line: the world's own parameter file.
  out.world = config::LoadWorldFile(world_path, params == trace.meta.end() ? "" : params->second);
  const std::string& mechanism = trace.Meta("mechanism");
  if (const auto seed_text = trace.meta.find("random_mechanism_seed");
      seed_text != trace.meta.end()) {
    const std::optional<std::uint64_t> seed = scenario::ParseSeed(seed_text->second);
    if (!seed)
      throw ReplayError("'# random_mechanism_seed': expected a seed of decimal digits, got '" +
                        seed_text->second + "'");
    // A trace of `ajar run --random-ranges FILE` names its ranges file; others drew from the shipped.
    const auto ranges = trace.meta.find("random_ranges");
    const scenario::RandomMechanism drawn = scenario::DrawRandomMechanism(
        *seed,
        ranges == trace.meta.end() ? scenario::ShippedRandomMechanismRanges()
                                   : scenario::LoadRandomMechanismRanges(ranges->second),
        out.world);
    out.world = scenario::RandomMechanismWorld(out.world, drawn);
  }
  const std::optional<int> index = out.world.FindMechanism(mechanism);
  if (!index)
    throw ReplayError(NoSuchMechanism(world_path, mechanism) + ", but the trace is of it");
  out.mechanism_index = *index;
  const bool world_has_base = out.world.robot.mobile_base.has_value();
  if (trace.Meta("has_base") != (world_has_base ? "1" : "0"))
    throw ReplayError("'# has_base: " + trace.Meta("has_base") + "', but the robot of " +
                      world_path + (world_has_base ? " has a mobile base" : " has none"));
  return out;
}

}  // namespace ajar::bench
