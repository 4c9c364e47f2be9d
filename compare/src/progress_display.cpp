#include "cellbreak/compare/progress_display.hpp"

#include <unistd.h>

#include <fmt/format.h>

namespace cellbreak::compare {

namespace {

std::string duration_text(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  if (s >= 3600) return fmt::format("{}h{:02}m", s / 3600, (s % 3600) / 60);
  if (s >= 60) return fmt::format("{}m{:02}s", s / 60, s % 60);
  return fmt::format("{}s", s);
}

}  // namespace

ProgressDisplay::ProgressDisplay(int total, int already_done, std::string prefix, std::FILE* out)
    : total_(total),
      done_(already_done),
      prefix_(std::move(prefix)),
      out_(out),
      terminal_(isatty(fileno(out)) != 0),
      start_(std::chrono::steady_clock::now()) {
  if (terminal_) {
    draw_bar();
  } else {
    std::fprintf(out_, "%s%d jobs, %d already finished\n", prefix_.c_str(), total_, done_);
    std::fflush(out_);
  }
}

void ProgressDisplay::draw_bar() {
  const int width = 30;
  const int filled = total_ > 0 ? width * done_ / total_ : width;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::string eta = "--";
  if (done_this_session_ > 0) {
    eta = duration_text(elapsed / done_this_session_ * (total_ - done_));
  }
  const std::string bar = std::string(filled, '#') + std::string(width - filled, '.');
  std::fprintf(out_, "\r%s[%s] %d/%d done, %d failed, ETA %s   ", prefix_.c_str(), bar.c_str(),
               done_, total_, failed_, eta.c_str());
  std::fflush(out_);
}

void ProgressDisplay::job_finished(const std::string& label, bool ok, double seconds) {
  std::lock_guard lock(mutex_);
  ++done_;
  ++done_this_session_;
  if (!ok) ++failed_;
  if (terminal_) {
    draw_bar();
  } else {
    std::fprintf(out_, "%s%d/%d %s %s (%.1f s)\n", prefix_.c_str(), done_, total_, label.c_str(),
                 ok ? "ok" : "FAILED", seconds);
    std::fflush(out_);
  }
}

void ProgressDisplay::finish() {
  std::lock_guard lock(mutex_);
  if (terminal_) std::fprintf(out_, "\n");
  std::fflush(out_);
}

}  // namespace cellbreak::compare
