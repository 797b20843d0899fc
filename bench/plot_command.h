#pragma once
// `ajar plot`, the parent of the figure commands (`ajar plot quality`, `ajar plot trace`,
// `ajar plot deadband`): each command adds its subcommand to the one `plot`.
#include <CLI/CLI.hpp>

#include <filesystem>
#include <functional>
#include <string>

namespace ajar::bench {

/// The `plot` subcommand of `app`: created (needing one subcommand) by the first call, found by the
/// later ones.
inline CLI::App* PlotCommand(CLI::App* app) {
  const std::function<bool(CLI::App*)> is_plot = [](CLI::App* sub) {
    return sub->get_name() == "plot";
  };
  for (CLI::App* existing : app->get_subcommands(is_plot)) return existing;
  CLI::App* plot = app->add_subcommand("plot", "Draw a figure (PNG) from ajar's data");
  plot->require_subcommand(1);
  return plot;
}

/// Where a figure command writes its CSV: `csv_path` if given, else `png_path` with the extension
/// .csv (png_path + ".csv" if that is png_path itself).
inline std::string CsvPathFor(const std::string& png_path, const std::string& csv_path) {
  if (!csv_path.empty()) return csv_path;
  std::string path = std::filesystem::path(png_path).replace_extension(".csv").string();
  if (path == png_path) path += ".csv";
  return path;
}

}  // namespace ajar::bench
