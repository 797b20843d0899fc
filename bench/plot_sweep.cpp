#include "plot_sweep.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <system_error>

#include "ajar/config/world_file.h"
#include "cli_conventions.h"
#include "plot_command.h"
#include "plot_script.h"

namespace ajar::bench {
namespace {

using nlohmann::ordered_json;

// Axes drawn as the figure's own axes; the rest go into the labels.
constexpr std::size_t kDrawnAxes = 2;

std::string Number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", value);
  return text;
}
std::string NumberOr(const std::optional<double>& value) { return value ? Number(*value) : ""; }

// A CSV field: quoted if it holds a comma, a quote or a line break (the reasons may).
std::string Field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

std::string Label(const std::string& mechanism, const std::string& controller,
                  const ordered_json& overrides, const SweepGroup& group) {
  std::string label = mechanism;
  if (group.several_controllers) label += " / " + controller;
  for (std::size_t i = kDrawnAxes; i < group.axes.size(); ++i) {
    const auto value = overrides.find(group.axes[i]);
    label +=
        ", " + group.axes[i] + "=" + (value == overrides.end() ? "" : OverrideValueText(*value));
  }
  return label;
}

const SweepGroup& GroupNamed(const std::vector<SweepGroup>& groups, const std::string& name) {
  for (const SweepGroup& g : groups)
    if (g.name == name) return g;
  throw std::invalid_argument("no sweep group '" + name + "'");
}

// A record's number (empty if absent or not a number: older lines lack some fields).
std::string NumberField(const ordered_json& record, const char* key) {
  const auto it = record.find(key);
  return it != record.end() && it->is_number() ? Number(it->get<double>()) : "";
}
std::string StringField(const ordered_json& record, const char* key) {
  const auto it = record.find(key);
  return it != record.end() && it->is_string() ? it->get<std::string>() : "";
}

// A group's name as part of a file name: what is not a letter, digit, '.', '-' or '_' becomes '_'.
std::string FileNamePart(std::string name) {
  for (char& c : name) {
    const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                       c == '.' || c == '-' || c == '_';
    if (!plain) c = '_';
  }
  return name;
}

}  // namespace

std::vector<SweepGroup> SweepGroups(const Summary& summary) {
  std::vector<SweepGroup> groups;
  // Per group: each grid path in first-seen order with its distinct values, and the controllers.
  std::vector<std::vector<std::pair<std::string, std::set<std::string>>>> paths;
  std::vector<std::set<std::string>> controllers;
  for (const SummaryRow& row : summary.rows) {
    auto it = std::find_if(groups.begin(), groups.end(),
                           [&](const SweepGroup& g) { return g.name == row.group; });
    if (it == groups.end()) {
      groups.push_back({row.group, {}, {}, false});
      paths.emplace_back();
      controllers.emplace_back();
      it = groups.end() - 1;
    }
    const auto g = static_cast<std::size_t>(it - groups.begin());
    controllers[g].insert(row.controller);
    for (const auto& [path, value] : row.overrides.items()) {
      auto& known = paths[g];
      auto p =
          std::find_if(known.begin(), known.end(), [&](const auto& k) { return k.first == path; });
      if (p == known.end()) p = known.insert(known.end(), {path, {}});
      p->second.insert(OverrideValueText(value));
    }
  }
  for (std::size_t g = 0; g < groups.size(); ++g) {
    groups[g].several_controllers = controllers[g].size() > 1;
    for (const auto& [path, values] : paths[g]) {
      if (values.size() > 1) groups[g].axes.push_back(path);
      else groups[g].fixed.push_back(path + "=" + *values.begin());
    }
  }
  return groups;
}

std::string SweepLabel(const SummaryRow& row, const SweepGroup& group) {
  return Label(row.mechanism, row.controller, row.overrides, group);
}

void WriteSweepCells(const Summary& summary, const std::vector<SweepGroup>& groups,
                     std::ostream& out) {
  out << "# suite: " << summary.suite << "\n# suite_hash: " << summary.suite_hash
      << "\n# episodes: " << summary.episodes << " of " << summary.suite_episodes << "\n";
  for (const SweepGroup& g : groups) {
    out << "# group " << g.name << ": axes=";
    for (std::size_t i = 0; i < g.axes.size(); ++i) out << (i > 0 ? "," : "") << g.axes[i];
    out << "; fixed=";
    for (std::size_t i = 0; i < g.fixed.size(); ++i) out << (i > 0 ? " " : "") << g.fixed[i];
    out << "\n";
  }
  out << "group,label,mechanism,controller,axis_1,value_1,axis_2,value_2,n,successes,success_rate,"
         "ci95_low,ci95_high,over_limit,limited,mechanisms";
  for (const MetricColumn& m : SummaryMetrics()) out << "," << m.json_key;
  out << "\n";
  for (const SummaryRow& row : summary.rows) {
    const SweepGroup& g = GroupNamed(groups, row.group);
    out << Field(row.group) << "," << Field(SweepLabel(row, g)) << "," << Field(row.mechanism)
        << "," << Field(row.controller);
    for (std::size_t i = 0; i < kDrawnAxes; ++i) {
      if (i < g.axes.size()) {
        const auto value = row.overrides.find(g.axes[i]);
        out << "," << Field(g.axes[i]) << ","
            << Field(value == row.overrides.end() ? "" : OverrideValueText(*value));
      } else {
        out << ",,";
      }
    }
    out << "," << row.n << "," << row.successes << ","
        << Number(static_cast<double>(row.successes) / row.n) << "," << Number(row.ci95.low) << ","
        << Number(row.ci95.high) << "," << row.over_limit << "," << row.limited << ","
        << row.mechanisms;
    for (const std::optional<double>& median : row.medians) out << "," << NumberOr(median);
    out << "\n";
  }
}

void WriteSweepEpisodes(const std::vector<ordered_json>& records,
                        const std::vector<SweepGroup>& groups, std::ostream& out,
                        const SummaryOptions& options) {
  std::vector<const ordered_json*> by_id;
  for (const ordered_json& r : records) by_id.push_back(&r);
  std::sort(by_id.begin(), by_id.end(), [](const ordered_json* a, const ordered_json* b) {
    return a->at("id").get<long>() < b->at("id").get<long>();
  });
  static const char* const kDrawn[] = {"required_force_N", "handle_distance_m", "handle_height_m",
                                       "initial_direction_error_deg"};
  std::vector<const char*> metrics;  // beyond the columns written anyway
  for (const MetricColumn& m : SummaryMetrics())
    if (std::string(m.field) != "time_s" && std::string(m.field) != "max_estimate_error_deg" &&
        std::string(m.field) != "peak_force_N")
      metrics.push_back(m.field);
  out << "id,group,label,mechanism,controller,mechanism_type,success,reason,time_s,"
         "max_estimate_error_deg,peak_force_N,handle_radius_m,mass_kg,damping,friction,"
         "spring_stiffness,spring_preload,kind,variant,force_limit_N";
  for (const char* key : kDrawn) out << "," << key;
  for (const char* key : metrics) out << "," << key;
  out << "\n";
  static const ordered_json kNone = ordered_json::object();
  for (const ordered_json* r : by_id) {
    const std::string group = StringField(*r, "group");
    const auto overrides = r->find("overrides");
    const auto perturbed = r->find("perturbed");
    const ordered_json& values =
        perturbed != r->end() && perturbed->is_object() ? *perturbed : kNone;
    const auto random_it = r->find("random_mechanism");
    const ordered_json& random =
        random_it != r->end() && random_it->is_object() ? *random_it : kNone;
    const auto drawn_it = random.find("drawn");
    const ordered_json& drawn = drawn_it != random.end() && drawn_it->is_object() ? *drawn_it : kNone;
    const std::string controller = StringField(*r, "controller");
    out << r->at("id").get<long>() << "," << Field(group) << ","
        << Field(Label(PoolLabel(*r, options), controller,
                       overrides != r->end() ? *overrides : kNone, GroupNamed(groups, group)))
        << "," << Field(StringField(*r, "mechanism")) << "," << Field(controller) << ","
        << Field(StringField(*r, "mechanism_type")) << ","
        << (r->value("success", false) ? 1 : 0) << "," << Field(StringField(*r, "reason")) << ","
        << NumberField(*r, "time_s") << "," << NumberField(*r, "max_estimate_error_deg") << ","
        << NumberField(*r, "peak_force_N") << "," << NumberField(*r, "handle_radius_m");
    for (const char* key : {"mass_kg", "damping", "friction", "spring_stiffness", "spring_preload"})
      out << "," << NumberField(values, key);
    out << "," << Field(StringField(random, "kind")) << "," << Field(StringField(random, "variant"))
        << "," << NumberField(*r, "force_limit_N");
    for (const char* key : kDrawn) out << "," << NumberField(drawn, key);
    for (const char* key : metrics) out << "," << NumberField(*r, key);
    out << "\n";
  }
}

std::vector<SweepFigure> SweepFigures(const Summary& summary, const std::vector<SweepGroup>& groups,
                                      const std::vector<std::string>& only, const std::string& dir,
                                      const std::string& prefix,
                                      const std::vector<ordered_json>& records) {
  std::set<std::string> random_groups;
  for (const ordered_json& r : records)
    if (r.contains("random_mechanism")) random_groups.insert(StringField(r, "group"));
  std::vector<SweepFigure> figures;
  const auto png = [&](const std::string& name) {
    return (std::filesystem::path(dir) / (prefix + "_" + name + ".png")).lexically_normal().string();
  };
  for (const SweepGroup& g : groups) {
    if (!only.empty() && std::find(only.begin(), only.end(), g.name) == only.end()) continue;
    const std::string base = FileNamePart(g.name);
    if (g.axes.empty()) {  // one figure of the group's episodes
      figures.push_back({g.name, png(base), false, 0, 0});
      continue;
    }
    std::vector<std::string> labels;
    for (const SummaryRow& row : summary.rows)
      if (row.group == g.name) {
        const std::string label = SweepLabel(row, g);
        if (std::find(labels.begin(), labels.end(), label) == labels.end()) labels.push_back(label);
      }
    const int count = static_cast<int>(labels.size());
    for (int first = 0, part = 1; first < count; first += kLabelsPerFigure, ++part)
      figures.push_back({g.name, png(part == 1 ? base : base + "_" + std::to_string(part)), false,
                         first, std::min(kLabelsPerFigure, count - first)});
    if (random_groups.count(g.name) > 0) figures.push_back({g.name, png(base + "_drawn"), true, 0, 0});
  }
  return figures;
}

PlotSweepCommand::PlotSweepCommand(CLI::App* app) {
  sweep_ = PlotCommand(app)->add_subcommand(
      "sweep",
      "Success and heat-map figures of a sweep's JSON lines (`ajar bench`), a PNG per group "
      "(bench/plot_sweep.h)");
  sweep_->add_option("files", paths_, "The JSON-lines files of one suite (its shards' outputs)")
      ->required()
      ->check(CLI::ExistingFile);
  sweep_->add_option("--out-dir", out_dir_,
                     "Folder of the CSVs and PNGs (default: the first file's)");
  sweep_->add_option("--prefix", prefix_,
                     "File names NAME_cells.csv, NAME_<group>.png ... (default: the first file's "
                     "name without its extension)");
  sweep_->add_option("--group", only_groups_, "Draw only this group (repeatable; default: all)");
  sweep_->add_option("--by", by_,
                     "Pool the rows as `ajar summary --by` does (default: a random mechanism by "
                     "its kind, a world's mechanism by its name; 'mechanism': one a label)")
      ->type_name("KEY,...")
      ->check([](const std::string& text) {
        std::string error;
        return ParsePoolKeys(text, &error) ? std::string() : error;
      });
}

int PlotSweepCommand::Run() const {
  const std::filesystem::path first(paths_.front());
  const std::string prefix = sweep_->count("--prefix") > 0 ? prefix_ : first.stem().string();
  if (!UsablePrefix("ajar plot sweep", prefix)) return kExitUsage;
  const std::vector<ordered_json> records = ReadSweepRecords(paths_, "ajar plot sweep", std::cerr);
  if (records.empty()) {
    std::cerr << "ajar plot sweep: no episodes in the files given\n";
    return kExitInputError;
  }
  SummaryOptions options;
  options.worst = 0;
  if (!by_.empty()) {
    std::string error;
    options.by = *ParsePoolKeys(by_, &error);
  }
  const Summary summary = Summarize(records, options);
  const std::vector<SweepGroup> groups = SweepGroups(summary);
  for (const std::string& name : only_groups_) {
    if (std::none_of(groups.begin(), groups.end(),
                     [&](const SweepGroup& g) { return g.name == name; })) {
      std::string known;
      for (const SweepGroup& g : groups) known += (known.empty() ? "" : ", ") + g.name;
      std::cerr << "ajar plot sweep: --group: no group '" << name << "' in the sweep (it has "
                << known << ")\n";
      return kExitInputError;
    }
  }
  const std::optional<std::filesystem::path> made_dir =
      MakeOutputDir("ajar plot sweep", out_dir_, first);
  if (!made_dir) return kExitInputError;
  const std::filesystem::path& dir = *made_dir;
  const std::string cells_path = (dir / (prefix + "_cells.csv")).lexically_normal().string();
  const std::string episodes_path = (dir / (prefix + "_episodes.csv")).lexically_normal().string();
  const auto write = [](const std::string& path, const auto& writer) {
    std::ofstream out(path);
    writer(out);
    out.flush();
    if (!out) throw std::runtime_error("cannot write the CSV file '" + path + "'");
  };
  write(cells_path, [&](std::ostream& out) { WriteSweepCells(summary, groups, out); });
  write(episodes_path,
        [&](std::ostream& out) { WriteSweepEpisodes(records, groups, out, options); });

  // The script draws the figures it is given: group, PNG, what ("grid" or "drawn"), labels.
  std::vector<std::string> args{cells_path, episodes_path};
  std::vector<std::string> pngs;
  for (const SweepFigure& f :
       SweepFigures(summary, groups, only_groups_, dir.string(), prefix, records)) {
    pngs.push_back(f.png);
    args.insert(args.end(), {f.group, f.png, f.drawn ? "drawn" : "grid",
                             std::to_string(f.first) + ":" + std::to_string(f.count)});
  }
  const std::string failure = RunPlotScript("sweep.py", args);
  if (!failure.empty()) {
    std::cerr << "ajar plot sweep: " << failure << "; the data is in " << cells_path << " and "
              << episodes_path << "\n";
    return kExitInputError;
  }
  std::printf("wrote %s %s", cells_path.c_str(), episodes_path.c_str());
  for (const std::string& png : pngs) std::printf(" %s", png.c_str());
  std::printf("\n");
  return 0;
}

}  // namespace ajar::bench
