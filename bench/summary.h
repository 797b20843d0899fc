#pragma once
// The summary of a sweep's JSON lines (`ajar bench`'s table, `ajar summary FILE...`): one row per
// group, key, controller and parameter setting (seeds pooled; the key: a random mechanism's kind,
// a world's mechanism's name, or the --by fields and bins) with the success rate and its 95 %
// Wilson interval, the episodes over the force limit and the medians of the outcome metrics; then
// the worst episodes, each with the command that runs it again. It is computed
// from the JSON lines alone, sorted by episode id, so the shards' files together give, byte for
// byte, the table of one unsharded run of the same episodes.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace ajar::bench {

/// The lines of a JSON-lines file. A last line without its newline is a torn write (a run killed
/// while writing it): left out of `records` and counted in `torn_tail`.
struct JsonLines {
  std::vector<nlohmann::ordered_json> records;
  std::vector<long> line_numbers;  ///< each record's line in the file, from 1
  /// The whole lines that are not JSON objects (a disk's or an editor's damage), by number:
  /// skipped.
  std::vector<long> bad_lines;
  std::uintmax_t complete_bytes = 0;  ///< the file's length up to the end of its last whole line
  bool torn_tail = false;
};
/// Reads `path`: every whole line that is a JSON object is a record, the others are skipped and
/// counted in bad_lines; a last line without its newline is torn. Throws std::runtime_error if
/// the file cannot be read.
JsonLines ReadJsonLines(const std::string& path);

/// The records of the files `paths` of one sweep, file after file, for the command `command`
/// ("ajar summary"): a torn last line and every line that is not a JSON object are left out, each
/// said on `warnings` with its file and line number, then their count. Throws as ReadJsonLines.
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

/// A numeric field of the JSON lines shown as a column of medians. To add a column for a new
/// result field, add its entry to SummaryMetrics(): the table, `--json` and the CSV of `ajar plot
/// sweep` take it from there; lines written before the field existed count as missing.
struct MetricColumn {
  const char* field;     ///< the JSON line's field, "peak_force_N"
  const char* header;    ///< the table's column header
  const char* format;    ///< printf format of one value, unit included: "%.1f N"
  const char* json_key;  ///< the row's key in `ajar summary --json`
  bool opened_only;      ///< the median over the episodes that opened (time to open)
  bool required;         ///< a line without it is not ajar's (an error); else it is left out
};
/// The columns, in the table's order: time to open (opened only), peak force, its 99th percentile,
/// perpendicular-force ratio, mean force across the motion, largest estimate error.
const std::vector<MetricColumn>& SummaryMetrics();

/// One part of a row's key beyond group, controller and setting (`ajar summary --by`):
/// `kind` (a random mechanism's drawn kind; a world's mechanism is its own kind, its name),
/// `variant`, `mechanism`, or a field of the JSON line: a string as it is, a number binned by
/// `bin_width` when given ("handle_radius_m:0.1": [0, 0.1), [0.1, 0.2), ...) or else by value.
/// A field name is looked up in the line, then its `perturbed` (the mechanism as it ran), then its
/// `random_mechanism.drawn`; a dotted name ("random_mechanism.drawn.target") is a path.
struct PoolKey {
  std::string field;
  std::optional<double> bin_width;
};
/// "kind,handle_radius_m:0.1" as keys; nullopt (and *error says why) for an empty part, a width
/// that is not a number > 0.
std::optional<std::vector<PoolKey>> ParsePoolKeys(const std::string& text, std::string* error);

struct SummaryOptions {
  /// The row key beyond group, controller and setting. Empty: pooled, a random mechanism by its
  /// kind, a world's mechanism by its name (so a world's suite keeps its table); {mechanism}:
  /// one row per mechanism.
  std::vector<PoolKey> by;
  /// How many episodes each "worst episodes" list names (largest peak force, longest time to
  /// open, failures); 0: no such section.
  int worst = 3;
  /// The program the rerun commands call ("ajar", or the path it was run as).
  std::string program = "ajar";
};

struct SummaryRow {
  std::string group;
  std::string world;
  /// What the row pools, its key beyond group, controller and setting: the mechanism's name, a
  /// random mechanism's kind, or the --by values joined by ", ".
  std::string mechanism;
  std::vector<std::string> by;  ///< the key's values, one per pool key
  std::string controller;
  nlohmann::ordered_json overrides = nlohmann::ordered_json::object();  ///< path -> value
  int n = 0;
  int successes = 0;
  Interval ci95;
  int mechanisms = 0;  ///< distinct mechanisms among the row's episodes
  /// Episodes whose peak handle force passed 110 % of their force limit (`force_limit_N`), of
  /// those whose line names the limit (`limited`; lines written before it have none).
  int over_limit = 0;
  int limited = 0;
  /// The medians of SummaryMetrics(), in its order; nullopt: no value (none opened, or the field
  /// is missing from every line of the row).
  std::vector<std::optional<double>> medians;
  /// The median of metric `field` (a SummaryMetrics() field); nullopt if none or no such metric.
  std::optional<double> Median(const std::string& field) const;
};

/// One episode of a "worst episodes" list and the command that runs it again.
struct WorstEpisode {
  long id = 0;
  std::string what;     ///< "group 'random', side-door (hinge left), estimator.window_size=10"
  std::string outcome;  ///< "peak 208.3 N (limit 60 N), opened in 4.52 s"
  std::string command;  ///< `ajar run ...`; empty where the line cannot say how (see note)
  std::string note;     ///< why the command may not give the same episode; empty if it does
};

struct WorstList {
  std::string title;  ///< "largest peak force"
  std::vector<WorstEpisode> episodes;
};

struct Summary {
  std::string suite;
  std::string suite_hash;
  long suite_episodes = 0;  ///< how many the suite has
  long episodes = 0;        ///< how many the lines hold
  int successes = 0;
  std::string by_header;  ///< the key's column header: "mechanism", "kind", "kind, handle_radius_m"
  std::vector<SummaryRow> rows;  ///< in the suite's order (group, key, controller, setting)
  std::vector<WorstList> worst;  ///< empty with SummaryOptions::worst == 0
  std::map<std::string, int> failure_reasons;  ///< reason -> episodes
};

/// A grid setting's value as the suite wrote it: a string as it is, a number or true/false as JSON.
std::string OverrideValueText(const nlohmann::ordered_json& value);

/// Summarizes the records of one suite (in any order). Throws ConfigError for records of
/// different suites, an episode id given twice, a record without the fields it needs, or a --by
/// field no record has (or a bin width on a field that is not a number).
Summary Summarize(std::vector<nlohmann::ordered_json> records, const SummaryOptions& options = {});

/// What the row of `record` pools under `options` (SummaryRow::mechanism): its kind, its
/// mechanism's name or its --by values.
std::string PoolLabel(const nlohmann::ordered_json& record, const SummaryOptions& options);

/// The command that runs the episode of `record` again (`ajar run --world W --random-mechanism S
/// ... --set path=value ... --perturbed key=value ... --seed SENSOR_SEED`), paths relative to the
/// current directory; empty when the line lacks `world_file` (written before it). *note says what
/// it cannot reproduce (a plugin's controller), empty otherwise.
std::string RerunCommand(const nlohmann::ordered_json& record, const std::string& program,
                         std::string* note);

/// The table `ajar bench` and `ajar summary` print, then the worst episodes.
std::string FormatSummary(const Summary& summary);
/// The same table as JSON (`ajar summary --json`); a median of nothing is null.
nlohmann::ordered_json SummaryToJson(const Summary& summary);

}  // namespace ajar::bench
