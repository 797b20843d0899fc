#pragma once
// The summary of a sweep's JSON lines (`ajar bench`'s table, `ajar summary FILE...`): one row per
// group key (group, world, mechanism, controller, parameter setting; seeds pooled) with the
// success rate and its 95 % Wilson interval and the medians of the outcome metrics. It is computed
// from the JSON lines alone, sorted by episode id, so the shards' files together give, byte for
// byte, the table of one unsharded run of the same episodes.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace ajar::bench {

/// The lines of a JSON-lines file. A last line without its newline is a torn write (a run killed
/// while writing it): left out of `records` and counted in `torn_tail`.
struct JsonLines {
  std::vector<nlohmann::ordered_json> records;
  std::uintmax_t complete_bytes = 0;  ///< the file's length up to the end of its last whole line
  bool torn_tail = false;
};
/// Reads `path`. Throws ConfigError naming file and line for a whole line that is not a JSON
/// object, std::runtime_error if it cannot be read.
JsonLines ReadJsonLines(const std::string& path);

/// The records of the files `paths` of one sweep, file after file, for the command `command`
/// ("ajar summary"): a torn last line is left out with a warning on `warnings`. Throws as
/// ReadJsonLines.
std::vector<nlohmann::ordered_json> ReadSweepRecords(const std::vector<std::string>& paths,
                                                     const std::string& command,
                                                     std::ostream& warnings);

/// A binomial proportion's confidence interval.
struct Interval {
  double low = 0;
  double high = 0;
};
/// Wilson's score interval for `successes` of `n` (> 0) at the normal quantile z (1.96: 95 %):
/// (p + z^2/2n +- z sqrt(p (1 - p)/n + z^2/4n^2)) / (1 + z^2/n), p = successes / n. Unlike
/// p +- z sqrt(p (1 - p)/n) it stays within [0, 1] and is not empty at 0 or n successes.
Interval WilsonInterval(int successes, int n, double z = 1.959963984540054);

/// The median (the mean of the middle two for an even count); nullopt for none.
std::optional<double> Median(std::vector<double> values);

struct SummaryRow {
  std::string group;
  std::string world;
  std::string mechanism;
  std::string controller;
  nlohmann::ordered_json overrides = nlohmann::ordered_json::object();  ///< path -> value
  int n = 0;
  int successes = 0;
  Interval ci95;
  std::optional<double> median_time_to_open_s;  ///< over the successful episodes
  std::optional<double> median_peak_force_N;    ///< over all episodes of the row, as the rest
  std::optional<double> median_perp_force_ratio;
  std::optional<double> median_max_estimate_error_deg;
};

struct Summary {
  std::string suite;
  std::string suite_hash;
  long suite_episodes = 0;  ///< how many the suite has
  long episodes = 0;        ///< how many the lines hold
  int successes = 0;
  std::vector<SummaryRow> rows;  ///< in the suite's order (by the rows' first episode id)
};

/// A grid setting's value as the suite wrote it: a string as it is, a number or true/false as JSON.
std::string OverrideValueText(const nlohmann::ordered_json& value);

/// Summarizes the records of one suite (in any order). Throws ConfigError for records of
/// different suites, an episode id given twice, or a record without the fields it needs.
Summary Summarize(std::vector<nlohmann::ordered_json> records);

/// The table `ajar bench` and `ajar summary` print.
std::string FormatSummary(const Summary& summary);
/// The same table as JSON (`ajar summary --json`); a median of nothing is null.
nlohmann::ordered_json SummaryToJson(const Summary& summary);

}  // namespace ajar::bench
