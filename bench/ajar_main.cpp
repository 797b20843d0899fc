// ajar: run episodes of compliant robots opening unknown mechanisms, headless.
//   ajar run, ajar list     (bench/run_command.h)
//   ajar plot quality ...   (bench/plot_quality.h)
//   ajar plot trace ...     (bench/plot_trace.h)
//   ajar plot deadband ...  (bench/plot_deadband.h)
//   ajar plot sweep ...     (bench/plot_sweep.h)
//   ajar replay ...         (bench/replay.h)
//   ajar tune-zone ...      (bench/tune_zone.h)
//   ajar robot check ...    (bench/robot_check.h)
//   ajar bench, ajar summary (bench/bench_command.h)
// Exit codes (cli_conventions.h): 0 ran (a failed episode is a result, not an error), 1 unusable
// input file or unwritable output (and any other failure: one message on stderr), 2 bad command
// line, 128 + N a sweep stopped by signal N (`ajar bench`).
#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <new>
#include <string>
#include <stdexcept>

#include "ajar/controller/config_error.h"
#include "ajar/geometry/kinematic_chain.h"
#include "bench_command.h"
#include "cli_conventions.h"
#include "plot_deadband.h"
#include "plot_quality.h"
#include "plot_sweep.h"
#include "plot_trace.h"
#include "replay.h"
#include "robot_check.h"
#include "run_command.h"
#include "tune_zone.h"

namespace {

using ajar::bench::kExitInputError;
using ajar::bench::kExitUsage;

int RunParsed(const ajar::bench::RunCommand& run, const ajar::bench::ListCommand& list,
              const ajar::bench::PlotQualityCommand& plot_quality,
              const ajar::bench::PlotTraceCommand& plot_trace,
              const ajar::bench::PlotDeadbandCommand& plot_deadband,
              const ajar::bench::PlotSweepCommand& plot_sweep,
              const ajar::bench::TuneZoneCommand& tune_zone,
              const ajar::bench::ReplayCommand& replay, const ajar::bench::BenchCommand& bench,
              const ajar::bench::SummaryCommand& summary,
              const ajar::bench::RobotCheckCommand& robot_check) {
  if (robot_check.parsed()) return robot_check.Run();
  if (plot_quality.parsed()) return plot_quality.Run();
  if (plot_trace.parsed()) return plot_trace.Run();
  if (plot_deadband.parsed()) return plot_deadband.Run();
  if (plot_sweep.parsed()) return plot_sweep.Run();
  if (tune_zone.parsed()) return tune_zone.Run();
  if (replay.parsed()) return replay.Run();
  if (bench.parsed()) return bench.Run();
  if (summary.parsed()) return summary.Run();
  if (list.parsed()) return list.Run();
  return run.Run();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"ajar: compliant robots opening unknown one-DoF mechanisms (Lutscher & Cheng)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", AJAR_VERSION);

  const ajar::bench::RunCommand run(&app);
  const ajar::bench::ListCommand list(&app);
  const ajar::bench::PlotQualityCommand plot_quality(&app);
  const ajar::bench::PlotTraceCommand plot_trace(&app);
  const ajar::bench::PlotDeadbandCommand plot_deadband(&app);
  const ajar::bench::PlotSweepCommand plot_sweep(&app);
  const ajar::bench::TuneZoneCommand tune_zone(&app);
  const ajar::bench::ReplayCommand replay(&app);
  const ajar::bench::RobotCheckCommand robot_check(&app);
  // The rerun commands `ajar bench` and `ajar summary` print call this program as it was called.
  const std::string program = argc > 0 ? argv[0] : "ajar";
  const ajar::bench::BenchCommand bench(&app, program);
  const ajar::bench::SummaryCommand summary(&app, program);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return e.get_exit_code() == 0 ? code : kExitUsage;
  }

  int code = kExitInputError;
  try {
    code = RunParsed(run, list, plot_quality, plot_trace, plot_deadband, plot_sweep, tune_zone,
                     replay, bench, summary, robot_check);
  } catch (const ajar::ConfigError& e) {  // a URDF's too (geometry::ModelError)
    std::cerr << "ajar: " << e.what() << "\n";
    return kExitInputError;
  } catch (const std::bad_alloc&) {
    std::cerr << "ajar: out of memory\n";
    return kExitInputError;
  } catch (const std::exception& e) {  // an output that cannot be written; a file's bad JSON
    std::cerr << "ajar: " << e.what() << "\n";
    return kExitInputError;
  } catch (...) {
    std::cerr << "ajar: stopped by an exception of an unknown type\n";
    return kExitInputError;
  }
  // What went to stdout must have arrived (a full disk, a closed pipe).
  std::cout.flush();
  if (!std::cout || std::fflush(stdout) != 0) {
    std::cerr << "ajar: cannot write the standard output (disk full?)\n";
    return kExitInputError;
  }
  return code;
}
