// Running `cellbreak` as a child process from the tests and the fuzz driver: an executable
// with argv (no shell), or the command line's own run_cli() in a forked copy of the test
// (the same code main() runs, without loading the executable's hundreds of shared
// libraries per case); stdout and stderr captured, a wall-clock limit after which the child
// is killed (a hang is a failure, reported as timed_out), and a helper for the input-error
// contract (exactly one line on stderr). Tests only.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace cellbreak::testing {

struct ProcessOutcome {
  int exit_code = -1;  // -1: killed by a signal or timed out
  bool timed_out = false;
  std::string out;
  std::string err;
};

inline std::string read_whole_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs `body` in a forked child whose stdout/stderr go to files in `scratch`; its return
// value is the exit status. A hang past the limit is killed and reported as timed_out.
inline ProcessOutcome run_forked(const std::function<int()>& body,
                                 const std::filesystem::path& scratch, double timeout_seconds) {
  std::filesystem::create_directories(scratch);
  const std::filesystem::path out_path = scratch / "stdout.txt";
  const std::filesystem::path err_path = scratch / "stderr.txt";
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int out = ::open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = ::open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(out, 1);
    ::dup2(err, 2);
    const int status = body();
    std::fflush(nullptr);
    ::_exit(status);
  }
  ProcessOutcome o;
  const auto start = std::chrono::steady_clock::now();
  int status = 0;
  for (;;) {
    const pid_t done = ::waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >
        timeout_seconds) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      o.timed_out = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  if (!o.timed_out && WIFEXITED(status)) o.exit_code = WEXITSTATUS(status);
  o.out = read_whole_file(out_path);
  o.err = read_whole_file(err_path);
  return o;
}

// Runs argv[0] with argv (no shell).
inline ProcessOutcome run_process(const std::vector<std::string>& argv,
                                  const std::filesystem::path& scratch, double timeout_seconds) {
  return run_forked(
      [&argv] {
        std::vector<char*> args;
        for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
        args.push_back(nullptr);
        ::execv(args[0], args.data());
        return 127;
      },
      scratch, timeout_seconds);
}

inline std::string cellbreak_executable() {
  const char* exe = std::getenv("CELLBREAK_EXE");
  return exe == nullptr ? std::string() : std::string(exe);
}

// Exactly one non-empty line, ending in a newline.
inline bool one_line(const std::string& text) {
  return !text.empty() && text.back() == '\n' && text.find('\n') == text.size() - 1;
}

}  // namespace cellbreak::testing
