#pragma once
// `ajar plot`, the parent of the figure commands (`ajar plot quality`, `ajar plot trace`,
// `ajar plot deadband`): each command adds its subcommand to the one `plot`.
#include <CLI/CLI.hpp>

#include <filesystem>
#include <functional>
#include <iostream>
#include <optional>
#include <string>
#include <system_error>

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

/// Whether `prefix` (--prefix, or its default) can start the figure files' names: not empty and
/// without '/'. Says why not on stderr for `command` ("ajar plot trace").
inline bool UsablePrefix(const std::string& command, const std::string& prefix) {
  if (!prefix.empty() && prefix.find('/') == std::string::npos) return true;
  std::cerr << command << ": --prefix: expected a file-name prefix without '/', got '" << prefix
            << "'\n";
  return false;
}

/// The folder a figure command writes to: `out_dir` (--out-dir) if given, else the folder of
/// `input`, made if missing; nullopt after saying on stderr for `command` that it cannot be made.
inline std::optional<std::filesystem::path> MakeOutputDir(const std::string& command,
                                                          const std::string& out_dir,
                                                          const std::filesystem::path& input) {
  const std::filesystem::path dir =
      !out_dir.empty() ? std::filesystem::path(out_dir)
                       : (input.has_parent_path() ? input.parent_path() : ".");
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (!error && std::filesystem::is_directory(dir)) return dir;
  std::cerr << command << ": --out-dir: cannot make the folder '" << dir.string() << "'"
            << (error ? " (" + error.message() + ")" : "") << "\n";
  return std::nullopt;
}

}  // namespace ajar::bench
