#pragma once
// A sweep's progress on stderr: done/total, episodes per second and the time left. On a terminal a
// bar redrawn in place (at most 10 times a second); in a log file (stderr not a terminal: a batch
// job) a line every 5 s or every 10 % of the episodes, whichever comes first.
#include <chrono>
#include <cstdio>

namespace ajar::bench {

class Progress {
 public:
  enum class Mode { kOff, kBar, kLines };
  /// kBar when `stream` is a terminal, kLines otherwise; kOff when quiet.
  static Mode ModeFor(std::FILE* stream, bool quiet);

  /// `total` episodes to report on, of which `already_done` (resumed) count as done from the
  /// start but not towards the rate. `command` begins each line of kLines ("ajar bench: 3/10 ...").
  Progress(long total, long already_done, Mode mode, std::FILE* stream = stderr,
           const char* command = "ajar bench");
  /// One more episode finished. Not thread-safe: call it under the sweep's lock.
  void EpisodeDone();
  /// The last report (a bar ends its line).
  void Finish();

 private:
  void Report(bool final_report);

  using Clock = std::chrono::steady_clock;
  long total_;
  long done_;
  long done_here_ = 0;  // in this run
  Mode mode_;
  std::FILE* stream_;
  const char* command_;
  Clock::time_point start_ = Clock::now();
  Clock::time_point last_report_ = start_;
  long last_reported_done_;
};

}  // namespace ajar::bench
