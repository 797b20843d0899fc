#pragma once
// The output file of `ajar bench`: one process writes it at a time (an advisory lock), an existing
// run is not overwritten unless asked, and what is written reaches the disk at checkpoints.
#include <cstdio>
#include <string>

namespace ajar::bench {

enum class OutputMode {
  kNew,     ///< a file that is missing or empty; one with lines is refused (UsageError)
  kForce,   ///< `--force`: emptied first, whatever it held
  kResume,  ///< `--resume`: kept, appended to
};

/// The JSON-lines file of a sweep, opened for appending under an exclusive advisory lock
/// (flock(2), released when the file is closed or the process ends, however it ends).
class SweepOutput {
 public:
  /// Opens (creates) `path` and takes the lock without waiting. Throws std::runtime_error when
  /// another process holds it (a second `ajar bench` on the same file) or the file cannot be
  /// opened; UsageError for kNew and a file that holds lines, naming --resume and --force.
  SweepOutput(std::string path, OutputMode mode);
  ~SweepOutput();
  SweepOutput(const SweepOutput&) = delete;
  SweepOutput& operator=(const SweepOutput&) = delete;

  const std::string& path() const { return path_; }
  std::FILE* file() const { return file_; }
  /// Whether it is a regular file (not a pipe or a device such as /dev/null).
  bool regular() const { return regular_; }
  /// Replaces the file's bytes with `bytes` (--resume dropping lines): written to a file beside
  /// it, synced and renamed over it, then opened and locked again. Throws as the constructor.
  void Replace(const std::string& bytes);
  /// Flushes and fsyncs. Throws std::runtime_error when that fails (a full disk).
  void Checkpoint();

 private:
  void Open(bool truncate);
  void Close();

  std::string path_;
  int fd_ = -1;
  std::FILE* file_ = nullptr;
  bool regular_ = false;
};

/// Writes `bytes` to `path` (replacing it through a file beside it, synced, then renamed).
/// Throws std::runtime_error naming the file when that fails.
void WriteFileDurably(const std::string& path, const std::string& bytes);

/// SIGINT and SIGTERM ask a running sweep to stop (StopSignal()); a second one ends the process at
/// once (the file stays resumable: at most its last line is torn, and --resume cuts it).
void InstallStopHandlers();
/// The signal that asked the sweep to stop, 0 while none did.
int StopSignal();

/// "SIGSEGV" for SIGSEGV; "signal N" for a number without a name.
std::string SignalName(int signal);

}  // namespace ajar::bench
