// Campaign progress: on a terminal (isatty(stderr)) one redrawn bar with counts and an
// ETA; otherwise one plain line per finished job. Thread-safe.
#pragma once

#include <chrono>
#include <cstdio>
#include <mutex>
#include <string>

namespace cellbreak::compare {

class ProgressDisplay {
 public:
  // `total` jobs for this process, `already_done` of them found finished on disk.
  ProgressDisplay(int total, int already_done, std::string prefix, std::FILE* out = stderr);
  void job_finished(const std::string& label, bool ok, double seconds);
  void finish();

 private:
  void draw_bar();
  std::mutex mutex_;
  int total_;
  int done_;
  int failed_ = 0;
  int done_this_session_ = 0;
  std::string prefix_;
  std::FILE* out_;
  bool terminal_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace cellbreak::compare
