#include "progress.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace ajar::bench {
namespace {

constexpr double kBarPeriod_s = 0.1;
constexpr double kLinePeriod_s = 5.0;
constexpr int kLineEveryPercent = 10;
constexpr int kBarWidth = 30;

// "1:05:09", "4:07", "0:03".
std::string Duration(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char text[32];
  if (s >= 3600) std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  else std::snprintf(text, sizeof text, "%ld:%02ld", s / 60, s % 60);
  return text;
}

}  // namespace

Progress::Mode Progress::ModeFor(std::FILE* stream, bool quiet) {
  if (quiet) return Mode::kOff;
  return isatty(fileno(stream)) ? Mode::kBar : Mode::kLines;
}

Progress::Progress(long total, long already_done, Mode mode, std::FILE* stream,
                   const char* command)
    : total_(total),
      done_(already_done),
      mode_(mode),
      stream_(stream),
      command_(command),
      last_reported_done_(already_done) {
  if (mode_ == Mode::kBar) Report(false);
}

void Progress::EpisodeDone() {
  ++done_;
  ++done_here_;
  if (mode_ == Mode::kOff) return;
  const double since_s = std::chrono::duration<double>(Clock::now() - last_report_).count();
  if (mode_ == Mode::kBar) {
    if (since_s >= kBarPeriod_s || done_ == total_) Report(false);
    return;
  }
  const long step = std::max(1L, total_ * kLineEveryPercent / 100);
  if (since_s >= kLinePeriod_s || done_ / step > last_reported_done_ / step) Report(false);
}

void Progress::Finish() {
  if (mode_ == Mode::kOff) return;
  if (mode_ == Mode::kBar) {
    Report(true);
  } else if (done_ != last_reported_done_) {
    Report(true);
  }
}

void Progress::Report(bool final_report) {
  const Clock::time_point now = Clock::now();
  const double elapsed_s = std::chrono::duration<double>(now - start_).count();
  const double rate = elapsed_s > 0 ? done_here_ / elapsed_s : 0;
  const std::string left =
      done_ == total_ ? "done" : rate > 0 ? Duration((total_ - done_) / rate) + " left" : "-- left";
  char text[160];
  std::snprintf(text, sizeof text, "%ld/%ld episodes, %.2f/s, %s", done_, total_, rate, left.c_str());
  if (mode_ == Mode::kBar) {
    const int filled = total_ > 0 ? static_cast<int>(kBarWidth * done_ / total_) : kBarWidth;
    std::fprintf(stream_, "\r[%s%s] %s\033[K", std::string(static_cast<std::size_t>(filled), '#').c_str(),
                 std::string(static_cast<std::size_t>(kBarWidth - filled), '.').c_str(), text);
    if (final_report) std::fputc('\n', stream_);
  } else {
    std::fprintf(stream_, "%s: %s\n", command_, text);
  }
  std::fflush(stream_);
  last_report_ = now;
  last_reported_done_ = done_;
}

}  // namespace ajar::bench
