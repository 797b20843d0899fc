#pragma once
// The figures of `ajar plot quality` and `ajar tune-zone` are drawn by Python scripts shipped in
// bench/plot/ (matplotlib, Debian's python3-matplotlib): the C++ side writes a CSV, the script
// turns it into a PNG. The scripts' folder and the interpreter are compiled in from CMake
// (AJAR_PLOT_DIR; AJAR_PYTHON, by default /usr/bin/python3, the interpreter Debian's matplotlib is
// installed for); the environment variable AJAR_PYTHON overrides the interpreter at run time.
#include <string>
#include <vector>

namespace ajar::bench {

/// The exit code by which a plot script says that matplotlib cannot be imported
/// (bench/plot/ajar_plot.py, MISSING_MATPLOTLIB).
inline constexpr int kPlotScriptMissingMatplotlib = 3;

/// Runs `<python> <AJAR_PLOT_DIR>/<script> <args...>` and waits for it; the script's own output
/// goes to ajar's. Returns "" when it exited 0, else one sentence for the user saying what is
/// missing: the interpreter, matplotlib, or that the script failed (with its exit status).
std::string RunPlotScript(const std::string& script, const std::vector<std::string>& args);

/// The last step of a command that writes a figure: RunPlotScript(script, {csv_path, png_path}),
/// then "wrote CSV and PNG" on stdout and exit code 0, or "<command>: <what failed>; the data is
/// in CSV" on stderr and kExitInputError (cli_conventions.h).
int DrawFigure(const std::string& command, const std::string& script, const std::string& csv_path,
               const std::string& png_path);

}  // namespace ajar::bench
