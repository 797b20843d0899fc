#include "summary.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <stdexcept>

#include "ajar/config/world_file.h"

namespace ajar::bench {
namespace {

using nlohmann::ordered_json;

// A field of a record, checked: a file that is not ajar's says so instead of crashing.
const ordered_json& Need(const ordered_json& record, const char* key, ordered_json::value_t type) {
  const auto it = record.find(key);
  const bool number = type == ordered_json::value_t::number_float;
  if (it == record.end() || (number ? !it->is_number() : it->type() != type)) {
    const auto id = record.find("id");
    throw ConfigError("the record of episode " +
                      (id == record.end() ? std::string("?") : id->dump()) + ": field '" + key +
                      "' is missing or of the wrong type (not a line of ajar bench?)");
  }
  return *it;
}
std::string NeedString(const ordered_json& r, const char* key) {
  return Need(r, key, ordered_json::value_t::string).get<std::string>();
}
double NeedNumber(const ordered_json& r, const char* key) {
  return Need(r, key, ordered_json::value_t::number_float).get<double>();
}
long NeedId(const ordered_json& r) {
  const auto it = r.find("id");
  if (it == r.end() || !it->is_number_integer() || it->get<long>() < 0)
    throw ConfigError("a record without a whole-number field 'id' (not a line of ajar bench?)");
  return it->get<long>();
}

// "path=value, ..." for the table; "-" for the parameter file as it is.
std::string SettingText(const ordered_json& overrides) {
  std::string text;
  for (const auto& [path, value] : overrides.items())
    text += (text.empty() ? "" : ", ") + path + "=" + OverrideValueText(value);
  return text.empty() ? "-" : text;
}

std::string Format(const char* format, double value) {
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}
std::string FormatOr(const char* format, const std::optional<double>& value) {
  return value ? Format(format, *value) : "-";
}
ordered_json JsonOr(const std::optional<double>& value) {
  return value ? ordered_json(*value) : ordered_json(nullptr);
}

}  // namespace

JsonLines ReadJsonLines(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open file");
  JsonLines out;
  std::string line;
  for (long number = 1; std::getline(in, line); ++number) {
    if (in.eof()) {  // no newline after it: torn
      out.torn_tail = true;
      break;
    }
    ordered_json record = ordered_json::parse(line, nullptr, /*allow_exceptions=*/false);
    if (!record.is_object())
      throw ConfigError(path + ":" + std::to_string(number) +
                        ": not a JSON object (a line of ajar bench)");
    out.records.push_back(std::move(record));
    out.complete_bytes += line.size() + 1;
  }
  if (in.bad()) throw std::runtime_error(path + ": read error");
  return out;
}

Interval WilsonInterval(int successes, int n, double z) {
  const double p = static_cast<double>(successes) / n;
  const double z2n = z * z / n;
  const double centre = (p + z2n / 2) / (1 + z2n);
  const double half = z / (1 + z2n) * std::sqrt(p * (1 - p) / n + z2n / (4.0 * n));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

std::optional<double> Median(std::vector<double> v) {
  if (v.empty()) return std::nullopt;
  std::sort(v.begin(), v.end());
  const std::size_t mid = v.size() / 2;
  return v.size() % 2 == 1 ? v[mid] : (v[mid - 1] + v[mid]) / 2;
}

std::vector<ordered_json> ReadSweepRecords(const std::vector<std::string>& paths,
                                           const std::string& command, std::ostream& warnings) {
  std::vector<ordered_json> records;
  for (const std::string& path : paths) {
    JsonLines lines = ReadJsonLines(path);
    if (lines.torn_tail)
      warnings << command << ": " << path << ": its last line is incomplete (a run killed while "
                  "writing it): left out\n";
    for (auto& r : lines.records) records.push_back(std::move(r));
  }
  return records;
}

std::string OverrideValueText(const ordered_json& value) {
  return value.is_string() ? value.get<std::string>() : value.dump();
}

Summary Summarize(std::vector<ordered_json> records) {
  std::vector<std::pair<long, const ordered_json*>> by_id;
  for (const ordered_json& r : records) by_id.emplace_back(NeedId(r), &r);
  std::sort(by_id.begin(), by_id.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  Summary s;
  struct Samples {
    std::vector<double> time_s, peak_N, perp, error_deg;
  };
  std::vector<Samples> samples;
  std::map<std::string, std::size_t> row_of;  // group key -> row
  for (std::size_t i = 0; i < by_id.size(); ++i) {
    const auto& [id, record] = by_id[i];
    const ordered_json& r = *record;
    if (i > 0 && by_id[i - 1].first == id)
      throw ConfigError("episode " + std::to_string(id) +
                        " is given twice (overlapping shards, or a "
                        "file given twice?)");
    const std::string hash = NeedString(r, "suite_hash");
    if (i == 0) {
      s.suite = NeedString(r, "suite");
      s.suite_hash = hash;
      s.suite_episodes = static_cast<long>(NeedNumber(r, "suite_episodes"));
    } else if (hash != s.suite_hash) {
      throw ConfigError("episode " + std::to_string(id) + " is of another suite (hash " + hash +
                        ", episode " + std::to_string(by_id[0].first) + ": " + s.suite_hash +
                        "): summarize one suite's files at a time");
    }
    SummaryRow key;
    key.group = NeedString(r, "group");
    key.world = NeedString(r, "world");
    key.mechanism = NeedString(r, "mechanism");
    key.controller = NeedString(r, "controller");
    key.overrides = Need(r, "overrides", ordered_json::value_t::object);
    const std::string key_text = ordered_json::array({key.group, key.world, key.mechanism,
                                                      key.controller, key.overrides}).dump();
    const auto [it, added] = row_of.emplace(key_text, s.rows.size());
    if (added) {
      s.rows.push_back(key);
      samples.emplace_back();
    }
    SummaryRow& row = s.rows[it->second];
    Samples& x = samples[it->second];
    const bool success = Need(r, "success", ordered_json::value_t::boolean).get<bool>();
    ++row.n;
    ++s.episodes;
    if (success) {
      ++row.successes;
      ++s.successes;
      x.time_s.push_back(NeedNumber(r, "time_s"));
    }
    x.peak_N.push_back(NeedNumber(r, "peak_force_N"));
    x.perp.push_back(NeedNumber(r, "perp_force_ratio"));
    x.error_deg.push_back(NeedNumber(r, "max_estimate_error_deg"));
  }
  for (std::size_t i = 0; i < s.rows.size(); ++i) {
    SummaryRow& row = s.rows[i];
    row.ci95 = WilsonInterval(row.successes, row.n);
    row.median_time_to_open_s = Median(samples[i].time_s);
    row.median_peak_force_N = Median(samples[i].peak_N);
    row.median_perp_force_ratio = Median(samples[i].perp);
    row.median_max_estimate_error_deg = Median(samples[i].error_deg);
  }
  return s;
}

std::string FormatSummary(const Summary& s) {
  std::vector<std::vector<std::string>> cells = {
      {"group", "mechanism", "controller", "params", "n", "success", "95% interval", "time to open",
       "peak force", "perp. ratio", "est. error"}};
  for (const SummaryRow& r : s.rows) {
    cells.push_back(
        {r.group, r.mechanism, r.controller, SettingText(r.overrides), std::to_string(r.n),
         std::to_string(r.successes) + " (" + Format("%.0f%%", 100.0 * r.successes / r.n) + ")",
         Format("%.0f", 100 * r.ci95.low) + "-" + Format("%.0f%%", 100 * r.ci95.high),
         FormatOr("%.2f s", r.median_time_to_open_s), FormatOr("%.1f N", r.median_peak_force_N),
         FormatOr("%.2f", r.median_perp_force_ratio),
         FormatOr("%.2f deg", r.median_max_estimate_error_deg)});
  }
  constexpr std::size_t kFirstNumberColumn = 4;  // text columns left-aligned, numbers right
  std::vector<std::size_t> width(cells[0].size(), 0);
  for (const auto& row : cells)
    for (std::size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].size());
  std::string out = "suite " + s.suite + " (" + s.suite_hash + "): " + std::to_string(s.episodes) +
                    " of " + std::to_string(s.suite_episodes) + " episodes, " +
                    std::to_string(s.successes) + " opened; medians over a row's episodes (time to "
                    "open: over those that opened)\n";
  for (const auto& row : cells) {
    std::string line;
    for (std::size_t c = 0; c < row.size(); ++c) {
      const std::string pad(width[c] - row[c].size(), ' ');
      line += (c ? "  " : "") + (c < kFirstNumberColumn ? row[c] + pad : pad + row[c]);
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out += line + "\n";
  }
  std::vector<std::pair<std::string, std::string>> worlds;  // group -> world, in the table's order
  for (const SummaryRow& r : s.rows)
    if (worlds.empty() || worlds.back().first != r.group) worlds.emplace_back(r.group, r.world);
  out += "worlds:";
  for (std::size_t i = 0; i < worlds.size(); ++i)
    out += (i ? "; " : " ") + worlds[i].first + " = " + worlds[i].second;
  return out + "\n";
}

ordered_json SummaryToJson(const Summary& s) {
  ordered_json rows = ordered_json::array();
  for (const SummaryRow& r : s.rows) {
    rows.push_back({{"group", r.group},
                    {"world", r.world},
                    {"mechanism", r.mechanism},
                    {"controller", r.controller},
                    {"overrides", r.overrides},
                    {"n", r.n},
                    {"successes", r.successes},
                    {"success_rate", static_cast<double>(r.successes) / r.n},
                    {"ci95_low", r.ci95.low},
                    {"ci95_high", r.ci95.high},
                    {"median_time_to_open_s", JsonOr(r.median_time_to_open_s)},
                    {"median_peak_force_N", JsonOr(r.median_peak_force_N)},
                    {"median_perp_force_ratio", JsonOr(r.median_perp_force_ratio)},
                    {"median_max_estimate_error_deg", JsonOr(r.median_max_estimate_error_deg)}});
  }
  return {{"suite", s.suite},           {"suite_hash", s.suite_hash},
          {"suite_episodes", s.suite_episodes}, {"episodes", s.episodes},
          {"successes", s.successes},    {"rows", rows}};
}

}  // namespace ajar::bench
