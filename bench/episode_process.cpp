#include "episode_process.h"

#include <array>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <exception>
#include <stdexcept>

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "suite_runner.h"
#include "sweep_output.h"

namespace ajar::bench {
namespace {

// A report that starts with this byte is the text of a crash, not a JSON line.
constexpr char kCrashMark = '\x1f';
// The child's exit status after it reported a crash.
constexpr int kCrashedStatus = 70;

int report_fd = -1;  // the child's end of the pipe

void WriteAll(int fd, const std::string& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;  // the sweep is gone: nobody to tell
    done += static_cast<std::size_t>(n);
  }
}

// std::terminate in the child (an exception out of a noexcept function, or none caught): says what
// and ends the child.
[[noreturn]] void ReportTermination() {
  std::string what = "std::terminate called";
  if (const std::exception_ptr error = std::current_exception()) {
    try {
      std::rethrow_exception(error);
    } catch (const std::exception& e) {
      what = std::string("uncaught exception: ") + e.what();
    } catch (...) {
      what = "uncaught exception of a type not derived from std::exception";
    }
  }
  WriteAll(report_fd, kCrashMark + what);
  _exit(kCrashedStatus);
}

[[noreturn]] void RunChild(const Suite& suite, const SuiteEpisode& e, int fd, pid_t sweep) {
  // The child ends with the sweep, however the sweep ends (a SIGKILL too): it would otherwise run
  // its episode on, for nobody, holding the output file's lock (its descriptor is inherited).
  if (prctl(PR_SET_PDEATHSIG, SIGKILL) != 0 || getppid() != sweep) _exit(kCrashedStatus);
  report_fd = fd;
  std::signal(SIGINT, SIG_IGN);
  std::signal(SIGTERM, SIG_IGN);
  std::set_terminate(ReportTermination);
  try {
    const std::string line = EpisodeRecord(suite, e, RunSuiteEpisode(suite, e)).dump() + "\n";
    WriteAll(fd, line);
  } catch (...) {
    ReportTermination();
  }
  _exit(0);  // not exit(): the sweep's buffers and atexit handlers are the parent's
}

double Seconds(const timeval& t) {
  return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
}

}  // namespace

EpisodeProcess::EpisodeProcess(const Suite& suite, const SuiteEpisode& e)
    : suite_(&suite), episode_(&e), start_(std::chrono::steady_clock::now()) {
  int ends[2];
  if (pipe2(ends, O_CLOEXEC) != 0)
    throw std::runtime_error(std::string("cannot make a pipe for an episode: ") +
                             std::strerror(errno));
  const pid_t sweep = getpid();
  pid_ = fork();
  if (pid_ < 0) {
    const std::string why = std::strerror(errno);
    close(ends[0]);
    close(ends[1]);
    throw std::runtime_error("cannot start a process for episode " + std::to_string(e.id) + ": " +
                             why);
  }
  if (pid_ == 0) {
    close(ends[0]);
    RunChild(suite, e, ends[1], sweep);
  }
  close(ends[1]);
  fd_ = ends[0];
}

EpisodeProcess::~EpisodeProcess() {
  if (fd_ >= 0) close(fd_);
  if (pid_ > 0) {
    kill(pid_, SIGKILL);
    while (waitpid(pid_, nullptr, 0) < 0 && errno == EINTR) {
    }
  }
}

bool EpisodeProcess::Read() {
  std::array<char, 65536> buffer;
  const ssize_t n = read(fd_, buffer.data(), buffer.size());
  if (n > 0) report_.append(buffer.data(), static_cast<std::size_t>(n));
  if (n < 0 && errno == EINTR) return false;
  return n <= 0;  // the end of the file (or an error: the child's report ends here either way)
}

std::string EpisodeProcess::Finish() {
  int status = 0;
  rusage usage{};
  while (wait4(pid_, &status, 0, &usage) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  close(fd_);
  fd_ = -1;
  cpu_s_ = Seconds(usage.ru_utime) + Seconds(usage.ru_stime);
  wall_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const bool whole = !report_.empty() && report_.front() != kCrashMark && report_.back() == '\n';
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && whole) return report_;
  std::string reason;
  if (!report_.empty() && report_.front() == kCrashMark) reason = report_.substr(1);
  else if (WIFSIGNALED(status)) reason = SignalName(WTERMSIG(status));
  else if (WIFEXITED(status) && WEXITSTATUS(status) != 0)
    reason = "exit status " + std::to_string(WEXITSTATUS(status));
  else reason = "no result";
  sim::EpisodeResult crashed = FailedEpisodeResult(*suite_, *episode_, "crashed: " + reason);
  crashed.wall_time_s = wall_s_;
  return EpisodeRecord(*suite_, *episode_, crashed).dump() + "\n";
}

}  // namespace ajar::bench
