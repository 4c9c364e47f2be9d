#include "cellbreak/compare/child_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <thread>

#include <fmt/format.h>

extern char** environ;

namespace cellbreak::compare {

namespace {

bool is_launcher_variable(const char* entry) {
  for (const char* prefix :
       {"OMPI_", "PMIX_", "PMI_", "HYDRA_", "MPI_LOCALRANKID", "MPI_LOCALNRANKS"}) {
    if (std::strncmp(entry, prefix, std::strlen(prefix)) == 0) return true;
  }
  return false;
}

}  // namespace

ChildOutcome run_child_process(const std::vector<std::string>& argv,
                               const std::filesystem::path& stdout_path,
                               const std::filesystem::path& stderr_path, double timeout_seconds) {
  if (argv.empty()) throw std::runtime_error("run_child_process: empty command");
  // Everything the child needs is prepared before fork: after fork only
  // async-signal-safe calls are allowed (the campaign is multi-threaded).
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  std::vector<char*> env;
  for (char** e = environ; *e != nullptr; ++e) {
    if (!is_launcher_variable(*e)) env.push_back(*e);
  }
  env.push_back(nullptr);
  const std::string out_name = stdout_path.string(), err_name = stderr_path.string();
  const pid_t parent = getpid();

  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(fmt::format("fork failed: {}", std::strerror(errno)));
  if (pid == 0) {
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(127);  // the parent died before prctl
    setpgid(0, 0);
    const int out = open(out_name.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    const int err = open(err_name.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    const int in = open("/dev/null", O_RDONLY | O_CLOEXEC);
    if (out < 0 || err < 0 || in < 0) _exit(126);
    dup2(in, 0);
    dup2(out, 1);
    dup2(err, 2);
    execve(args[0], args.data(), env.data());
    _exit(127);
  }

  ChildOutcome outcome;
  const auto start = std::chrono::steady_clock::now();
  for (;;) {
    int status = 0;
    const pid_t r = waitpid(pid, &status, WNOHANG);
    if (r == pid) {
      if (WIFEXITED(status)) outcome.exit_code = WEXITSTATUS(status);
      if (WIFSIGNALED(status)) outcome.signal = WTERMSIG(status);
      return outcome;
    }
    if (r < 0 && errno != EINTR) {
      throw std::runtime_error(fmt::format("waitpid failed: {}", std::strerror(errno)));
    }
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (timeout_seconds > 0 && elapsed > timeout_seconds && !outcome.timed_out) {
      outcome.timed_out = true;
      kill(-pid, SIGKILL);  // the child's process group: it and anything it started
      kill(pid, SIGKILL);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(elapsed < 1.0 ? 5 : 50));
  }
}

std::string last_line_of(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  }
  if (last.size() > 300) last = last.substr(0, 300) + "...";
  return last;
}

std::string describe_failure(const ChildOutcome& o, const std::string& last_stderr_line,
                             double timeout_seconds) {
  std::string what;
  if (o.timed_out) {
    what = fmt::format("timed out after {} s", timeout_seconds);
  } else if (o.signal != 0) {
    what = fmt::format("killed by signal {}", o.signal);
  } else {
    what = fmt::format("exit code {}", o.exit_code);
  }
  if (!last_stderr_line.empty()) what += ": " + last_stderr_line;
  return what;
}

}  // namespace cellbreak::compare
