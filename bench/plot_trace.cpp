#include "plot_trace.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <system_error>

#include "cli_conventions.h"
#include "plot_command.h"
#include "plot_script.h"

namespace ajar::bench {
namespace {

// The figures bench/plot/trace.py draws, DIR/PREFIX_<name>.png (kept in step with its FIGURES).
constexpr std::array<const char*, 4> kFigures{"opening", "force", "estimate", "top_view"};

// The next line that is neither empty nor a '#' comment; false at the end.
bool NextDataLine(std::istream& in, std::string* line) {
  while (std::getline(in, *line)) {
    if (!line->empty() && line->back() == '\r') line->pop_back();
    if (!line->empty() && line->front() != '#') return true;
  }
  return false;
}

}  // namespace

const std::vector<std::string>& RequiredTraceColumns() {
  static const std::vector<std::string> columns = [] {
    std::vector<std::string> names{"time_s", "opening"};
    for (const char* vector : {"f_WH_N", "tangent_W", "p_WH_m", "d_hat_W", "explore_W"})
      for (const char* axis : {"_x", "_y", "_z"}) names.push_back(std::string(vector) + axis);
    names.insert(names.end(), {"base_x_m", "base_y_m"});
    return names;
  }();
  return columns;
}

std::vector<std::string> CsvColumnNames(std::istream& in) {
  std::string line;
  std::vector<std::string> names;
  if (!NextDataLine(in, &line)) return names;
  std::stringstream fields(line);
  std::string name;
  while (std::getline(fields, name, ',')) names.push_back(name);
  return names;
}

std::string MissingTraceColumns(const std::vector<std::string>& columns) {
  std::string missing;
  for (const std::string& name : RequiredTraceColumns()) {
    if (std::find(columns.begin(), columns.end(), name) != columns.end()) continue;
    missing += (missing.empty() ? "" : ", ") + name;
  }
  return missing.empty() ? "" : "it lacks the columns " + missing;
}

PlotTraceCommand::PlotTraceCommand(CLI::App* app) {
  trace_ = PlotCommand(app)->add_subcommand(
      "trace",
      "Figures of one episode from `ajar run --trace FILE.csv`: opening, handle force along and "
      "across the motion, estimate error, top view (bench/plot_trace.h)");
  trace_->add_option("trace", trace_path_, "The trace (CSV) written by `ajar run --trace`")
      ->required();
  trace_->add_option("--out-dir", out_dir_, "Folder of the PNGs (default: the trace's)");
  trace_->add_option("--prefix", prefix_,
                     "File names NAME_opening.png ... (default: the trace's name without .csv)");
}

int PlotTraceCommand::Run() const {
  const std::filesystem::path trace(trace_path_);
  const std::string prefix = trace_->count("--prefix") > 0 ? prefix_ : trace.stem().string();
  if (!UsablePrefix("ajar plot trace", prefix)) return kExitUsage;
  const auto input_error = [&](const std::string& what) {
    std::cerr << "ajar plot trace: " << trace_path_ << ": " << what << "\n";
    return kExitInputError;
  };
  std::error_code error;
  if (!std::filesystem::is_regular_file(trace, error))
    return input_error("no such file (write one with `ajar run --trace FILE.csv`)");
  std::ifstream in(trace);
  if (!in) return input_error("cannot be read");
  const std::vector<std::string> columns = CsvColumnNames(in);
  if (columns.empty()) return input_error("has no header row: not a trace of `ajar run --trace`");
  if (const std::string missing = MissingTraceColumns(columns); !missing.empty())
    return input_error("not a trace of `ajar run --trace` (ajar/sim/trace_writer.h): " + missing);
  std::string row;
  if (!NextDataLine(in, &row)) return input_error("has no rows (the episode took no step)");

  const std::optional<std::filesystem::path> made_dir =
      MakeOutputDir("ajar plot trace", out_dir_, trace);
  if (!made_dir) return kExitInputError;
  const std::filesystem::path& dir = *made_dir;
  const std::string failure = RunPlotScript("trace.py", {trace_path_, dir.string(), prefix});
  if (!failure.empty()) {
    std::cerr << "ajar plot trace: " << failure << "\n";
    return kExitInputError;
  }
  std::printf("wrote");
  for (const char* figure : kFigures)
    std::printf(" %s", (dir / (prefix + "_" + figure + ".png")).lexically_normal().c_str());
  std::printf("\n");
  return 0;
}

}  // namespace ajar::bench
