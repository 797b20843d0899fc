#pragma once
// One episode of a suite in a child process of its own (`ajar bench --isolate`, and always for a
// controller plugin): whatever the episode does to its process (a segmentation fault in a plugin,
// an exception out of a noexcept Update(), abort()), the sweep goes on and the episode is a line
// of its own, reason `crashed: SIGSEGV` (the signal's name) or `crashed: uncaught exception:
// <what>`. The child is a fork of the sweep: it runs the episode as the sweep's own threads do
// and sends its JSON line back over a pipe, so the lines are the same bit for bit.
#include <sys/types.h>

#include <chrono>
#include <string>

#include "suite.h"

namespace ajar::bench {

class EpisodeProcess {
 public:
  /// Forks the child that runs episode `e` of `suite`. The child ignores SIGINT and SIGTERM (the
  /// sweep decides what becomes of its episodes). Throws std::runtime_error when no process can
  /// be made. Call it from a process with no other thread: the child must not inherit a lock
  /// another thread held.
  EpisodeProcess(const Suite& suite, const SuiteEpisode& e);
  /// Kills and reaps a child still running.
  ~EpisodeProcess();
  EpisodeProcess(const EpisodeProcess&) = delete;
  EpisodeProcess& operator=(const EpisodeProcess&) = delete;

  long id() const { return episode_->id; }
  /// The pipe's end to wait on (poll(2)) for the child's report.
  int fd() const { return fd_; }
  /// Reads what is there of the child's report; true once the child has closed the pipe.
  bool Read();
  /// After Read() returned true: reaps the child and returns the episode's JSON line with its
  /// newline: the child's own, or the record of the crash that ended it.
  std::string Finish();
  /// The CPU time the child used and its wall time, s (after Finish()).
  double cpu_s() const { return cpu_s_; }
  double wall_s() const { return wall_s_; }

 private:
  const Suite* suite_;
  const SuiteEpisode* episode_;
  pid_t pid_ = -1;
  int fd_ = -1;
  std::string report_;
  std::chrono::steady_clock::time_point start_;
  double cpu_s_ = 0;
  double wall_s_ = 0;
};

}  // namespace ajar::bench
