#include "summary.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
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
  std::uintmax_t bytes = 0;
  for (long number = 1; std::getline(in, line); ++number) {
    if (in.eof()) {  // no newline after it: torn
      out.torn_tail = true;
      break;
    }
    bytes += line.size() + 1;
    out.complete_bytes = bytes;
    ordered_json record = ordered_json::parse(line, nullptr, /*allow_exceptions=*/false);
    if (!record.is_object()) {
      out.bad_lines.push_back(number);
      continue;
    }
    out.records.push_back(std::move(record));
    out.line_numbers.push_back(number);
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
  constexpr std::size_t kNamed = 20;  // bad lines named one by one, per file
  std::vector<ordered_json> records;
  std::size_t bad = 0;
  for (const std::string& path : paths) {
    JsonLines lines = ReadJsonLines(path);
    for (std::size_t i = 0; i < lines.bad_lines.size() && i < kNamed; ++i)
      warnings << command << ": " << path << ":" << lines.bad_lines[i]
               << ": not a JSON object (a line of ajar bench): skipped\n";
    if (lines.bad_lines.size() > kNamed)
      warnings << command << ": " << path << ": " << lines.bad_lines.size() - kNamed
               << " more lines that are not JSON objects: skipped\n";
    bad += lines.bad_lines.size();
    if (lines.torn_tail)
      warnings << command << ": " << path << ": its last line is incomplete (a run killed while "
                  "writing it): left out\n";
    for (auto& r : lines.records) records.push_back(std::move(r));
  }
  if (bad > 0)
    warnings << command << ": " << bad << " corrupt line" << (bad == 1 ? "" : "s")
             << " skipped; the table is of the other " << records.size() << " episodes\n";
  return records;
}

std::string OverrideValueText(const ordered_json& value) {
  return value.is_string() ? value.get<std::string>() : value.dump();
}

// A seed of a line: a string of digits (schema 2) or a number (schema 1), as its digits.
static std::string SeedText(const ordered_json& seed) { return OverrideValueText(seed); }

const std::vector<MetricColumn>& SummaryMetrics() {
  static const std::vector<MetricColumn> metrics = {
      {"time_s", "time to open", "%.2f s", "median_time_to_open_s", true, true},
      {"peak_force_N", "peak force", "%.1f N", "median_peak_force_N", false, true},
      // Lines written before these fields existed lack them: left out of those rows.
      {"p99_force_N", "p99 force", "%.1f N", "median_p99_force_N", false, false},
      {"perp_force_ratio", "perp. ratio", "%.2f", "median_perp_force_ratio", false, true},
      {"mean_perp_force_N", "across", "%.2f N", "median_mean_perp_force_N", false, false},
      {"max_estimate_error_deg", "est. error", "%.2f deg", "median_max_estimate_error_deg", false,
       true},
  };
  return metrics;
}

std::optional<double> SummaryRow::Median(const std::string& field) const {
  const std::vector<MetricColumn>& metrics = SummaryMetrics();
  for (std::size_t i = 0; i < metrics.size() && i < medians.size(); ++i)
    if (field == metrics[i].field) return medians[i];
  return std::nullopt;
}

std::optional<std::vector<PoolKey>> ParsePoolKeys(const std::string& text, std::string* error) {
  std::vector<PoolKey> keys;
  std::string part;
  std::istringstream in(text);
  const auto fail = [&](const std::string& why) {
    *error = why;
    return std::nullopt;
  };
  while (std::getline(in, part, ',')) {
    PoolKey key;
    const std::size_t colon = part.find(':');
    key.field = part.substr(0, colon);
    if (key.field.empty())
      return fail("expected FIELD or FIELD:WIDTH parts separated by ',', got '" + text + "'");
    if (colon != std::string::npos) {
      const std::string width = part.substr(colon + 1);
      char* end = nullptr;
      const double w = std::strtod(width.c_str(), &end);
      if (width.empty() || *end != '\0' || !std::isfinite(w) || w <= 0)
        return fail("the bin width of '" + key.field + "' must be a number > 0, got '" + width +
                    "'");
      key.bin_width = w;
    }
    for (const PoolKey& earlier : keys)
      if (earlier.field == key.field) return fail("'" + key.field + "' is given twice");
    keys.push_back(key);
  }
  if (keys.empty() || text.back() == ',')
    return fail("expected FIELD or FIELD:WIDTH parts separated by ',', got '" + text + "'");
  return keys;
}

namespace {

const ordered_json* RandomPart(const ordered_json& r) {
  const auto it = r.find("random_mechanism");
  return it != r.end() && it->is_object() ? &*it : nullptr;
}

// The value of pool key `field` in a record: a JSON value, or null where the record has none.
ordered_json PoolValue(const ordered_json& r, const std::string& field) {
  const ordered_json* random = RandomPart(r);
  if (field == "kind" || field == "variant") {
    if (random && random->contains(field)) return (*random)[field];
    return field == "kind" ? r.value("mechanism", ordered_json(nullptr)) : ordered_json(nullptr);
  }
  if (field.find('.') != std::string::npos) {
    const ordered_json* at = &r;
    std::string part;
    std::istringstream in(field);
    while (std::getline(in, part, '.')) {
      if (!at->is_object() || !at->contains(part)) return nullptr;
      at = &(*at)[part];
    }
    return *at;
  }
  if (r.contains(field) && !r[field].is_object()) return r[field];
  const auto perturbed = r.find("perturbed");
  if (perturbed != r.end() && perturbed->is_object() && perturbed->contains(field))
    return (*perturbed)[field];
  if (random && random->contains("drawn") && (*random)["drawn"].contains(field))
    return (*random)["drawn"][field];
  return nullptr;
}

std::string NumberText(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

// A key part's text and its place in the row order (bins by their index, the rest by first
// appearance: numbers below everything else).
struct KeyPart {
  std::string text;
  double bin = 0;  // the bin's index, or the value of an unbinned number
  bool numeric = false;
};

KeyPart PoolPart(const ordered_json& r, const PoolKey& key) {
  const ordered_json value = PoolValue(r, key.field);
  if (value.is_null()) return {"n/a", 0, false};
  if (key.bin_width) {
    if (!value.is_number())
      throw ConfigError("--by " + key.field + ":" + NumberText(*key.bin_width) + ": episode " +
                        r.value("id", ordered_json(nullptr)).dump() + "'s '" + key.field +
                        "' is " + value.dump() + ", not a number to bin");
    const double w = *key.bin_width;
    const double bin = std::floor(value.get<double>() / w);
    return {key.field + " " + NumberText(bin * w) + "-" + NumberText((bin + 1) * w), bin, true};
  }
  if (value.is_number()) return {key.field + " " + value.dump(), value.get<double>(), true};
  return {value.is_string() ? value.get<std::string>() : value.dump(), 0, false};
}

// Shell quoting for a word of a printed command: as it is when plain, else in single quotes.
std::string ShellWord(const std::string& word) {
  const bool plain = !word.empty() && std::all_of(word.begin(), word.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || std::strchr("_./=:,+-@%", c) != nullptr;
  });
  if (plain) return word;
  std::string quoted = "'";
  for (char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

std::string RelativePath(const std::string& absolute) {
  std::error_code error;
  const std::filesystem::path here = std::filesystem::current_path(error);
  if (error) return absolute;
  const std::filesystem::path relative = std::filesystem::path(absolute).lexically_proximate(here);
  const std::string text = relative.string();
  return text.empty() || text.size() >= absolute.size() ? absolute : text;
}

// The setting as "path=value, ..." with the kind and variant of a random mechanism before it.
std::string WhatText(const ordered_json& r) {
  std::string what = "group '" + r.value("group", std::string("?")) + "', ";
  const ordered_json* random = RandomPart(r);
  what += random ? r.value("mechanism", std::string("?")) + " (" +
                       random->value("describe", std::string("?")) + ")"
                 : r.value("mechanism", std::string("?"));
  const auto overrides = r.find("overrides");
  if (overrides != r.end() && overrides->is_object() && !overrides->empty())
    what += ", " + SettingText(*overrides);
  return what;
}

std::string OutcomeText(const ordered_json& r) {
  std::string text = "peak " + Format("%.1f N", r.value("peak_force_N", 0.0));
  if (r.contains("force_limit_N") && r["force_limit_N"].is_number())
    text += " (limit " + Format("%g N", r["force_limit_N"].get<double>()) + ")";
  const bool opened = r.value("success", false);
  text += opened ? ", opened in " + Format("%.2f s", r.value("time_s", 0.0))
                 : ", failed after " + Format("%.2f s", r.value("time_s", 0.0)) + ": " +
                       r.value("reason", std::string("?"));
  text += ", est. error " + Format("%.2f deg", r.value("max_estimate_error_deg", 0.0));
  return text;
}

WorstEpisode Worst(const ordered_json& r, const std::string& program) {
  WorstEpisode w;
  w.id = r.value("id", 0L);
  w.what = WhatText(r);
  w.outcome = OutcomeText(r);
  w.command = RerunCommand(r, program, &w.note);
  return w;
}

}  // namespace

std::string PoolLabel(const ordered_json& r, const SummaryOptions& options) {
  const std::vector<PoolKey> by =
      !options.by.empty() ? options.by
                          : std::vector<PoolKey>{{RandomPart(r) ? "kind" : "mechanism", std::nullopt}};
  std::string label;
  for (std::size_t k = 0; k < by.size(); ++k) label += (k ? ", " : "") + PoolPart(r, by[k]).text;
  return label;
}

std::string RerunCommand(const ordered_json& r, const std::string& program, std::string* note) {
  note->clear();
  const auto world = r.find("world_file");
  if (world == r.end() || !world->is_string()) {
    *note = "the line has no world_file (written by an older ajar)";
    return "";
  }
  std::vector<std::string> words{program, "run", "--world", RelativePath(world->get<std::string>())};
  if (r.contains("params_file") && r["params_file"].is_string())
    words.insert(words.end(), {"--params", RelativePath(r["params_file"].get<std::string>())});
  const ordered_json* random = RandomPart(r);
  if (random) {
    words.insert(words.end(), {"--random-mechanism", SeedText((*random)["seed"])});
    if (random->contains("ranges_file") && (*random)["ranges_file"].is_string())
      words.insert(words.end(),
                   {"--random-ranges", RelativePath((*random)["ranges_file"].get<std::string>())});
  } else {
    words.insert(words.end(), {"--mechanism", r.value("mechanism", std::string())});
  }
  const std::string start =
      r.value("start", std::string(r.contains("plan_time_ms") ? "home" : "grasped"));
  words.insert(words.end(), {"--start", start});
  const std::string controller = r.value("controller", std::string());
  if (controller == "joint" || controller == "follow" || controller == "cartesian")
    words.insert(words.end(), {"--controller", controller});
  else
    *note = "controller '" + controller + "' is a plugin's: add --controller-plugin LIB";
  const auto overrides = r.find("overrides");
  if (overrides != r.end() && overrides->is_object())
    for (const auto& [path, value] : overrides->items())
      words.insert(words.end(), {"--set", path + "=" + OverrideValueText(value)});
  // The values the mechanism ran with where they differ from its own (a random one's drawn
  // values; a world's mechanism: every value but a zero, which a perturbation leaves zero).
  const auto perturbed = r.find("perturbed");
  if (perturbed != r.end() && perturbed->is_object()) {
    for (const auto& [key, value] : perturbed->items()) {
      if (!value.is_number()) continue;
      const ordered_json* drawn = random && random->contains("drawn") ? &(*random)["drawn"] : nullptr;
      const bool same = drawn ? drawn->contains(key) && (*drawn)[key] == value
                              : value.get<double>() == 0;
      if (!same) words.insert(words.end(), {"--perturbed", key + "=" + value.dump()});
    }
  }
  words.insert(words.end(), {"--seed", SeedText(r.value("sensor_seed", ordered_json(0)))});
  std::string command;
  for (const std::string& word : words) command += (command.empty() ? "" : " ") + ShellWord(word);
  return command;
}

Summary Summarize(std::vector<ordered_json> records, const SummaryOptions& options) {
  std::vector<std::pair<long, const ordered_json*>> by_id;
  for (const ordered_json& r : records) by_id.emplace_back(NeedId(r), &r);
  std::sort(by_id.begin(), by_id.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  const std::vector<MetricColumn>& metrics = SummaryMetrics();
  Summary s;
  bool any_random = false, any_named = false;
  for (const auto& [id, record] : by_id) (RandomPart(*record) ? any_random : any_named) = true;
  const bool pooled_default = options.by.empty();
  if (pooled_default) {
    s.by_header = any_random && any_named ? "kind or mechanism" : any_random ? "kind" : "mechanism";
  } else {
    for (const PoolKey& key : options.by) {
      s.by_header += (s.by_header.empty() ? "" : ", ") + key.field;
      if (key.field == "kind" || key.field == "variant" || key.field == "mechanism") continue;
      const bool somewhere = std::any_of(by_id.begin(), by_id.end(), [&](const auto& e) {
        return !PoolValue(*e.second, key.field).is_null();
      });
      if (!somewhere)
        throw ConfigError("--by " + key.field + ": no episode's line has a field '" + key.field +
                          "' (nor in its 'perturbed' or 'random_mechanism.drawn')");
    }
  }

  struct Samples {
    std::vector<std::vector<double>> values;
    std::set<std::string> mechanisms;
    long first_id = 0;
    std::vector<double> order;  // the sort key
  };
  std::vector<Samples> samples;
  std::map<std::string, std::size_t> row_of;  // row key -> row
  // First appearances: the ranks that order the rows like the suite's episodes.
  std::map<std::string, int> rank;
  const auto rank_of = [&rank](const std::string& domain, const std::string& value) {
    const auto [it, added] = rank.emplace(domain + '\0' + value, static_cast<int>(rank.size()));
    return static_cast<double>(it->second);
  };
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
    const std::string mechanism = NeedString(r, "mechanism");
    key.controller = NeedString(r, "controller");
    key.overrides = Need(r, "overrides", ordered_json::value_t::object);
    std::vector<double> order{rank_of("group", key.group)};
    const std::vector<PoolKey> by =
        !pooled_default ? options.by
                        : std::vector<PoolKey>{{RandomPart(r) ? "kind" : "mechanism", std::nullopt}};
    for (std::size_t k = 0; k < by.size(); ++k) {
      const KeyPart part = PoolPart(r, by[k]);
      key.by.push_back(part.text);
      key.mechanism += (k ? ", " : "") + part.text;
      order.push_back(part.numeric ? 0 : 1);  // numbers first, then by first appearance
      order.push_back(part.numeric ? part.bin : rank_of(key.group + '\0' + by[k].field, part.text));
    }
    order.push_back(rank_of("controller", key.controller));
    order.push_back(rank_of(key.group + '\0' + "setting", key.overrides.dump()));
    const std::string key_text = ordered_json::array({key.group, key.world, key.mechanism,
                                                      key.controller, key.overrides}).dump();
    const auto [it, added] = row_of.emplace(key_text, s.rows.size());
    if (added) {
      s.rows.push_back(key);
      samples.push_back({std::vector<std::vector<double>>(metrics.size()), {}, id, order});
    }
    SummaryRow& row = s.rows[it->second];
    Samples& x = samples[it->second];
    x.mechanisms.insert(mechanism);
    const bool success = Need(r, "success", ordered_json::value_t::boolean).get<bool>();
    ++row.n;
    ++s.episodes;
    if (success) {
      ++row.successes;
      ++s.successes;
    } else {
      ++s.failure_reasons[r.value("reason", std::string("?"))];
    }
    for (std::size_t m = 0; m < metrics.size(); ++m) {
      if (metrics[m].opened_only && !success) continue;
      if (metrics[m].required) {
        x.values[m].push_back(NeedNumber(r, metrics[m].field));
      } else {
        const auto v = r.find(metrics[m].field);
        if (v != r.end() && v->is_number()) x.values[m].push_back(v->get<double>());
      }
    }
    const auto limit = r.find("force_limit_N");
    if (limit != r.end() && limit->is_number()) {
      ++row.limited;
      if (NeedNumber(r, "peak_force_N") > 1.1 * limit->get<double>()) ++row.over_limit;
    }
  }
  for (std::size_t i = 0; i < s.rows.size(); ++i) {
    SummaryRow& row = s.rows[i];
    row.ci95 = WilsonInterval(row.successes, row.n);
    row.mechanisms = static_cast<int>(samples[i].mechanisms.size());
    for (std::size_t m = 0; m < metrics.size(); ++m)
      row.medians.push_back(Median(samples[i].values[m]));
  }
  // The suite's order: group, key (bins by value, the rest as they first came), controller,
  // setting; the first episode id breaks ties.
  std::vector<std::size_t> order(s.rows.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&samples](std::size_t a, std::size_t b) {
    if (samples[a].order != samples[b].order) return samples[a].order < samples[b].order;
    return samples[a].first_id < samples[b].first_id;
  });
  std::vector<SummaryRow> sorted;
  for (std::size_t i : order) sorted.push_back(std::move(s.rows[i]));
  s.rows = std::move(sorted);

  if (options.worst > 0) {
    const auto list = [&](const std::string& title, auto keep, auto worse) {
      std::vector<const ordered_json*> picked;
      for (const auto& [id, record] : by_id)
        if (keep(*record)) picked.push_back(record);
      std::stable_sort(picked.begin(), picked.end(), worse);
      WorstList out{title, {}};
      for (std::size_t k = 0; k < picked.size() && k < static_cast<std::size_t>(options.worst); ++k)
        out.episodes.push_back(Worst(*picked[k], options.program));
      s.worst.push_back(std::move(out));
    };
    const auto by_number = [](const char* field) {
      return [field](const ordered_json* a, const ordered_json* b) {
        return a->value(field, 0.0) > b->value(field, 0.0);
      };
    };
    list("largest peak force", [](const ordered_json&) { return true; },
         by_number("peak_force_N"));
    list("longest time to open", [](const ordered_json& r) { return r.value("success", false); },
         by_number("time_s"));
    list("failures (first by id)", [](const ordered_json& r) { return !r.value("success", false); },
         [](const ordered_json*, const ordered_json*) { return false; });
  }
  return s;
}

std::string FormatSummary(const Summary& s) {
  const std::vector<MetricColumn>& metrics = SummaryMetrics();
  std::vector<std::string> header = {"group", s.by_header, "controller", "params", "n",
                                     "success", "95% interval"};
  const bool limits = std::any_of(s.rows.begin(), s.rows.end(),
                                  [](const SummaryRow& r) { return r.limited > 0; });
  for (std::size_t m = 0; m < metrics.size(); ++m) {
    header.push_back(metrics[m].header);
    if (limits && std::string(metrics[m].field) == "peak_force_N") header.push_back("> 1.1 limit");
  }
  std::vector<std::vector<std::string>> cells = {header};
  for (const SummaryRow& r : s.rows) {
    std::vector<std::string> row = {
        r.group, r.mechanism, r.controller, SettingText(r.overrides), std::to_string(r.n),
        std::to_string(r.successes) + " (" + Format("%.0f%%", 100.0 * r.successes / r.n) + ")",
        Format("%.0f", 100 * r.ci95.low) + "-" + Format("%.0f%%", 100 * r.ci95.high)};
    for (std::size_t m = 0; m < metrics.size(); ++m) {
      row.push_back(FormatOr(metrics[m].format, m < r.medians.size() ? r.medians[m] : std::nullopt));
      if (limits && std::string(metrics[m].field) == "peak_force_N")
        row.push_back(r.limited == 0 ? "-"
                                     : std::to_string(r.over_limit) + " (" +
                                           Format("%.0f%%", 100.0 * r.over_limit / r.limited) + ")");
    }
    cells.push_back(std::move(row));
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
    if (std::none_of(worlds.begin(), worlds.end(),
                     [&r](const auto& w) { return w.first == r.group; }))
      worlds.emplace_back(r.group, r.world);
  out += "worlds:";
  for (std::size_t i = 0; i < worlds.size(); ++i)
    out += (i ? "; " : " ") + worlds[i].first + " = " + worlds[i].second;
  out += "\n";
  if (s.worst.empty()) return out;
  out += "\nworst episodes (each with the command that runs it again):\n";
  for (const WorstList& list : s.worst) {
    if (list.title.rfind("failures", 0) == 0) {
      int failures = 0;
      std::string reasons;
      for (const auto& [reason, count] : s.failure_reasons) {
        failures += count;
        reasons += (reasons.empty() ? "" : ", ") + reason + " " + std::to_string(count);
      }
      out += "  failures: " + std::to_string(failures) +
             (failures ? " (" + reasons + ")" : std::string()) + "\n";
    } else {
      out += "  " + list.title + ":\n";
    }
    for (const WorstEpisode& w : list.episodes) {
      out += "    episode " + std::to_string(w.id) + ", " + w.what + ": " + w.outcome + "\n";
      if (!w.command.empty()) out += "      " + w.command + "\n";
      if (!w.note.empty()) out += "      (" + w.note + ")\n";
    }
  }
  return out;
}

ordered_json SummaryToJson(const Summary& s) {
  const std::vector<MetricColumn>& metrics = SummaryMetrics();
  ordered_json rows = ordered_json::array();
  for (const SummaryRow& r : s.rows) {
    ordered_json row{{"group", r.group},
                     {"world", r.world},
                     {"mechanism", r.mechanism},
                     {"by", r.by},
                     {"mechanisms", r.mechanisms},
                     {"controller", r.controller},
                     {"overrides", r.overrides},
                     {"n", r.n},
                     {"successes", r.successes},
                     {"success_rate", static_cast<double>(r.successes) / r.n},
                     {"ci95_low", r.ci95.low},
                     {"ci95_high", r.ci95.high},
                     {"over_limit", r.over_limit},
                     {"limited", r.limited}};
    for (std::size_t m = 0; m < metrics.size(); ++m)
      row[metrics[m].json_key] = JsonOr(m < r.medians.size() ? r.medians[m] : std::nullopt);
    rows.push_back(std::move(row));
  }
  ordered_json worst = ordered_json::array();
  for (const WorstList& list : s.worst) {
    ordered_json episodes = ordered_json::array();
    for (const WorstEpisode& w : list.episodes)
      episodes.push_back({{"id", w.id},
                          {"what", w.what},
                          {"outcome", w.outcome},
                          {"command", w.command},
                          {"note", w.note}});
    worst.push_back({{"title", list.title}, {"episodes", episodes}});
  }
  return {{"suite", s.suite},
          {"suite_hash", s.suite_hash},
          {"suite_episodes", s.suite_episodes},
          {"episodes", s.episodes},
          {"successes", s.successes},
          {"by", s.by_header},
          {"rows", rows},
          {"failure_reasons", s.failure_reasons},
          {"worst", worst}};
}

}  // namespace ajar::bench
