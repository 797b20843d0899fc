#include "sweep_output.h"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <stdexcept>
#include <utility>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include "suite_runner.h"

namespace ajar::bench {
namespace {

std::string SystemError(const std::string& path, const std::string& what) {
  return path + ": " + what + ": " + std::strerror(errno);
}

std::atomic<int> stop_signal{0};

extern "C" void OnStopSignal(int signal) {
  int none = 0;
  if (!stop_signal.compare_exchange_strong(none, signal)) {
    std::signal(signal, SIG_DFL);  // the second: end now
    std::raise(signal);
  }
}

}  // namespace

SweepOutput::SweepOutput(std::string path, OutputMode mode) : path_(std::move(path)) {
  Open(mode == OutputMode::kForce);
  struct stat info {};
  if (mode == OutputMode::kNew && fstat(fd_, &info) == 0 && S_ISREG(info.st_mode) &&
      info.st_size > 0) {
    Close();
    throw UsageError(path_ + " holds the lines of a run already: give --resume to continue it, "
                     "--force to overwrite it, or another --out");
  }
}

SweepOutput::~SweepOutput() { Close(); }

void SweepOutput::Open(bool truncate) {
  fd_ = open(path_.c_str(), O_RDWR | O_CREAT | O_APPEND | O_CLOEXEC, 0666);
  if (fd_ < 0) throw std::runtime_error(SystemError(path_, "cannot open for writing"));
  if (flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const bool held = errno == EWOULDBLOCK;
    const std::string why = held ? path_ + ": another process (a second ajar bench?) is writing "
                                           "it (it holds the file's lock): wait for it to end, or "
                                           "give another --out"
                                 : SystemError(path_, "cannot lock");
    Close();
    throw std::runtime_error(why);
  }
  struct stat info {};
  regular_ = fstat(fd_, &info) == 0 && S_ISREG(info.st_mode);
  if (truncate && regular_ && ftruncate(fd_, 0) != 0) {
    const std::string why = SystemError(path_, "cannot empty");
    Close();
    throw std::runtime_error(why);
  }
  file_ = fdopen(fd_, "ab");
  if (file_ == nullptr) {
    const std::string why = SystemError(path_, "cannot open for writing");
    Close();
    throw std::runtime_error(why);
  }
}

void SweepOutput::Close() {
  if (file_ != nullptr) std::fclose(file_);  // closes fd_ too, and so releases the lock
  else if (fd_ >= 0) close(fd_);
  file_ = nullptr;
  fd_ = -1;
}

void SweepOutput::Replace(const std::string& bytes) {
  WriteFileDurably(path_, bytes);
  Close();  // the lock was on the file renamed over; take it on the new one
  Open(false);
}

void SweepOutput::Checkpoint() {
  if (std::fflush(file_) != 0 || fsync(fd_) != 0)
    throw std::runtime_error(SystemError(path_, "cannot write (disk full?)"));
}

void WriteFileDurably(const std::string& path, const std::string& bytes) {
  const std::string temporary = path + ".partial";
  const int fd = open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) throw std::runtime_error(SystemError(temporary, "cannot open for writing"));
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string why = SystemError(temporary, "cannot write (disk full?)");
      close(fd);
      unlink(temporary.c_str());
      throw std::runtime_error(why);
    }
    written += static_cast<std::size_t>(n);
  }
  const bool synced = fsync(fd) == 0;
  if (close(fd) != 0 || !synced || std::rename(temporary.c_str(), path.c_str()) != 0) {
    const std::string why = SystemError(path, "cannot write (disk full?)");
    unlink(temporary.c_str());
    throw std::runtime_error(why);
  }
}

void InstallStopHandlers() {
  struct sigaction action {};
  action.sa_handler = OnStopSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

int StopSignal() { return stop_signal.load(); }

std::string SignalName(int signal) {
  const char* abbrev = sigabbrev_np(signal);
  return abbrev ? std::string("SIG") + abbrev : "signal " + std::to_string(signal);
}

}  // namespace ajar::bench
