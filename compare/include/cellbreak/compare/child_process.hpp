// Running one step of a campaign as a child process: fork + execve with stdout/stderr
// sent to log files, the MPI launcher's variables removed from the child's environment
// (a child solver must not join the campaign's mpirun job), PR_SET_PDEATHSIG so that a
// campaign killed with SIGKILL takes its children with it, and an optional time limit.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace cellbreak::compare {

struct ChildOutcome {
  int exit_code = -1;  // when the child exited
  int signal = 0;      // when it was killed by a signal
  bool timed_out = false;
  bool ok() const { return signal == 0 && !timed_out && exit_code == 0; }
};

// argv[0] is the executable path. Throws std::runtime_error when the process cannot start.
ChildOutcome run_child_process(const std::vector<std::string>& argv,
                               const std::filesystem::path& stdout_path,
                               const std::filesystem::path& stderr_path,
                               double timeout_seconds = 0);

// The last non-empty line of a text file (at most 300 characters), "" if none.
std::string last_line_of(const std::filesystem::path& path);

// "exit code 3: <last stderr line>", "killed by signal 9", "timed out after 240 s".
std::string describe_failure(const ChildOutcome& outcome, const std::string& last_stderr_line,
                             double timeout_seconds);

}  // namespace cellbreak::compare
