#include "cellbreak/compare/campaign_runner.hpp"

#include <signal.h>
#include <unistd.h>

#include <cerrno>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

#include <fmt/format.h>

#include "cellbreak/compare/child_process.hpp"
#include "cellbreak/compare/progress_display.hpp"
#include "cellbreak/meshes/atomic_file.hpp"
#include "cellbreak/meshes/error.hpp"
#include "cellbreak/meshes/result_io.hpp"
#include "cellbreak/meshes/sample_io.hpp"

namespace cellbreak::compare {

namespace fs = std::filesystem;
using nlohmann::json;

void rank_from_environment(int& rank, int& ranks) {
  rank = 0;
  ranks = 1;
  for (const auto& [r, s] : {std::pair{"OMPI_COMM_WORLD_RANK", "OMPI_COMM_WORLD_SIZE"},
                             std::pair{"PMI_RANK", "PMI_SIZE"}}) {
    const char* rv = std::getenv(r);
    const char* sv = std::getenv(s);
    if (rv != nullptr && sv != nullptr) {
      rank = std::atoi(rv);
      ranks = std::max(1, std::atoi(sv));
      return;
    }
  }
}

bool job_finished(const fs::path& job_dir, bool* ok) {
  const fs::path marker = job_dir / kDoneMarker;
  std::ifstream in(marker);
  if (!in) return false;
  try {
    const json j = json::parse(in);
    if (ok != nullptr) *ok = j.at("status").get<std::string>() == "ok";
    return true;
  } catch (const std::exception&) {
    return false;  // cannot happen with atomic writes; treat as unfinished
  }
}

namespace {

std::string text_of(double v) {
  return fmt::format("{}", v);
}

const StepCommand& step_of(const CampaignSpec& spec, const std::string& method) {
  return method == "dem" ? spec.dem : spec.fem;
}

std::string executable_for(const StepCommand& step, const RunnerOptions& options) {
  return step.executable.empty() ? options.executable.string() : step.executable;
}

struct StepError {
  bool ok = true;
  std::string error;
  int exit_code = 0;
  int signal = 0;
  bool timed_out = false;
};

class CampaignExecution {
 public:
  CampaignExecution(const CampaignSpec& spec, const RunnerOptions& options)
      : spec_(spec), options_(options) {
    for (const RunKey& run : campaign_runs(spec)) {
      sample_locks_.emplace(run_label(run), std::make_unique<std::mutex>());
    }
  }

  // Returns true when the job ended ok.
  bool run_job(const Job& job) {
    const fs::path run_dir = run_directory(options_.output, job.run);
    const fs::path job_dir = run_dir / job.directory_name;
    const fs::path partial = run_dir / (job.directory_name + ".partial");
    fs::remove_all(partial);
    fs::remove_all(job_dir);
    fs::create_directories(partial);
    const auto start = std::chrono::steady_clock::now();

    StepError outcome = ensure_sample(job.run, run_dir);
    // Set when the run recorded platen contacts: the limit's time limit (0: none, as the step's).
    std::optional<double> limit_timeout;
    fs::path input = run_dir / "sample.json";
    if (outcome.ok && job.method == "fem" && job.young_over_cn > 0) {
      input = run_dir / fmt::format("sample_ecn_{}.json", job.young_over_cn);
      if (!fs::exists(input)) {
        meshes::Sample s = meshes::read_sample(run_dir / "sample.json");
        s.material.young = job.young_over_cn * s.material.cn;
        meshes::write_sample(s, input);
      }
    }
    if (outcome.ok) {
      const StepCommand& step = step_of(spec_, job.method);
      std::vector<std::string> argv{executable_for(step, options_), job.method, input.string(),
                                    "-o", partial.string()};
      const std::vector<std::string> args = job_arguments(step, job);
      argv.insert(argv.end(), args.begin(), args.end());
      outcome =
          run_step(argv, partial / "stdout.log", partial / "stderr.log", step.timeout_seconds);
      bool has_contacts = false;
      if (outcome.ok) {
        try {
          has_contacts = !meshes::read_result(partial / "result.json").platen_contacts.empty();
        } catch (const std::exception& e) {
          outcome = {false, fmt::format("unreadable result.json: {}", e.what()), 0, 0, false};
        }
      }
      if (has_contacts) limit_timeout = step.timeout_seconds;
    } else {
      outcome.error = "sample: " + outcome.error;
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    fs::rename(partial, job_dir);
    // The limit load of the run's own platen contacts (docs/limit.md), in the finished run's
    // directory before done.json: part of the job, but its failure is the limit's, reported by
    // the analysis, not the run's.
    if (outcome.ok && limit_timeout) {
      const fs::path limit_dir = job_dir / kRunLimitDirectory;
      fs::create_directories(limit_dir);
      (void)run_step({options_.executable.string(), "limit", input.string(), "--contacts",
                      job_dir.string(), "-o", limit_dir.string()},
                     limit_dir / "stdout.log", limit_dir / "stderr.log", *limit_timeout);
    }
    json done{{"status", outcome.ok ? "ok" : "failed"},
              {"method", job.method},
              {"run", run_label(job.run)},
              {"error", outcome.error},
              {"exit_code", outcome.exit_code},
              {"signal", outcome.signal},
              {"timed_out", outcome.timed_out},
              {"wall_seconds", seconds}};
    write_file_atomically(job_dir / kDoneMarker, done.dump(2) + "\n");
    return outcome.ok;
  }

 private:
  StepError run_step(const std::vector<std::string>& argv, const fs::path& out, const fs::path& err,
                     double timeout) {
    StepError e;
    try {
      const ChildOutcome o = run_child_process(argv, out, err, timeout);
      e.ok = o.ok();
      e.exit_code = o.exit_code;
      e.signal = o.signal;
      e.timed_out = o.timed_out;
      if (!e.ok) e.error = describe_failure(o, last_line_of(err), timeout);
    } catch (const std::exception& x) {
      e = {false, x.what(), -1, 0, false};
    }
    return e;
  }

  StepError ensure_sample(const RunKey& run, const fs::path& run_dir) {
    std::lock_guard lock(*sample_locks_.at(run_label(run)));
    const fs::path target = run_dir / "sample.json";
    if (fs::exists(target)) return {};
    {
      std::lock_guard failures_lock(failures_mutex_);
      if (auto it = sample_failures_.find(run_label(run)); it != sample_failures_.end()) {
        return it->second;
      }
    }
    // Private to this process (ranks may race on the same sample: both write the same bytes).
    const fs::path tmp = run_dir / fmt::format("sample.partial.{}", getpid());
    fs::remove_all(tmp);
    fs::create_directories(tmp);
    const auto& m = spec_.material;
    const auto& l = spec_.loading;
    std::vector<std::string> argv{executable_for(spec_.sample, options_),
                                  "sample",
                                  "--eta",
                                  text_of(run.eta),
                                  "--config",
                                  std::to_string(run.configuration),
                                  "--theta",
                                  text_of(run.theta_deg),
                                  "--cells",
                                  std::to_string(spec_.n_reference),
                                  "--diameter",
                                  text_of(spec_.diameter),
                                  "--lloyd",
                                  std::to_string(spec_.lloyd_iterations),
                                  "--boundary-segments",
                                  std::to_string(spec_.boundary_segments),
                                  "--seed",
                                  std::to_string(spec_.seed),
                                  "--law",
                                  m.law,
                                  "--cn",
                                  text_of(m.cn),
                                  "--ct",
                                  text_of(m.ct),
                                  "--gamma",
                                  text_of(m.gamma),
                                  "--mu",
                                  text_of(m.mu),
                                  "--density",
                                  text_of(m.density),
                                  "--young",
                                  text_of(m.young),
                                  "--poisson",
                                  text_of(m.poisson),
                                  "--load-increment",
                                  text_of(l.load_increment),
                                  "--time-step",
                                  text_of(l.time_step),
                                  "--platen-friction",
                                  text_of(l.platen_friction),
                                  "-o",
                                  (tmp / "sample.json").string()};
    argv.insert(argv.end(), spec_.sample.args.begin(), spec_.sample.args.end());
    StepError e =
        run_step(argv, tmp / "stdout.log", tmp / "stderr.log", spec_.sample.timeout_seconds);
    if (e.ok) {
      try {
        (void)meshes::read_sample(tmp / "sample.json");
        if (fs::exists(tmp / "sample.vtp")) fs::rename(tmp / "sample.vtp", run_dir / "sample.vtp");
        initial_limit(tmp, run_dir);
        fs::rename(tmp / "sample.json", target);  // last: its presence marks the sample done
      } catch (const std::exception& x) {
        e = {false, x.what(), 0, 0, false};
      }
    }
    fs::remove_all(tmp);
    if (!e.ok) {
      std::lock_guard failures_lock(failures_mutex_);
      sample_failures_[run_label(run)] = e;
    }
    return e;
  }

  // The limit load of the sample's initial platen contacts, once per sample, made beside it in
  // the sample's private directory and moved into the run directory before the sample (whose
  // arrival marks both done). A failure leaves the limit's logs and no result.json. Two ranks
  // may make it at once; install_directory keeps one.
  void initial_limit(const fs::path& tmp, const fs::path& run_dir) {
    const fs::path limit_dir = tmp / kInitialLimitDirectory;
    fs::create_directories(limit_dir);
    (void)run_step({options_.executable.string(), "limit", (tmp / "sample.json").string(), "-o",
                    limit_dir.string()},
                   limit_dir / "stdout.log", limit_dir / "stderr.log",
                   spec_.sample.timeout_seconds);
    install_directory(limit_dir, run_dir / kInitialLimitDirectory, "result.json");
  }

  const CampaignSpec& spec_;
  const RunnerOptions& options_;
  std::map<std::string, std::unique_ptr<std::mutex>> sample_locks_;
  std::mutex failures_mutex_;
  std::map<std::string, StepError> sample_failures_;  // guarded by failures_mutex_
};

void record_spec(const CampaignSpec& spec, const fs::path& root) {
  fs::create_directories(root);
  json j = campaign_to_json(spec);
  // Tolerances and analysis settings change no run: they may differ on a restart.
  const auto run_defining = [](json x) {
    x.erase("tolerances");
    x.erase("analysis");
    return x;
  };
  const fs::path file = root / "campaign.json";
  if (fs::exists(file)) {
    std::ifstream in(file);
    json old;
    try {
      old = json::parse(in);
    } catch (const std::exception&) {
      throw InputError(fmt::format("{}: unreadable campaign record", file.string()));
    }
    if (run_defining(old) != run_defining(j)) {
      throw InputError(fmt::format(
          "{}: this directory holds a different campaign (use another -o DIR)", file.string()));
    }
  }
  write_file_atomically(file, j.dump(2) + "\n");
}

void remove_leftover_partials(const CampaignSpec& spec, const fs::path& root) {
  for (const RunKey& run : campaign_runs(spec)) {
    const fs::path dir = run_directory(root, run);
    if (!fs::exists(dir)) continue;
    for (const auto& entry : fs::directory_iterator(dir)) {
      if (entry.path().filename().string().find(".partial") != std::string::npos) {
        fs::remove_all(entry.path());
      }
    }
  }
}

// The temporary files of atomic writes (NAME.tmp.PID) and private sample directories
// (sample.partial.PID) of processes that no longer run: a kill between write and rename
// (in a run or in the report phase) leaves them behind, and a resume removes them. Those of
// live processes (other ranks at work) are left alone.
bool stale_temporary(const std::string& name) {
  for (const char* marker : {".tmp.", "sample.partial."}) {
    const auto at = name.rfind(marker);
    if (at == std::string::npos) continue;
    const std::string pid = name.substr(at + std::string(marker).size());
    if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos) continue;
    const long value = std::strtol(pid.c_str(), nullptr, 10);
    if (value == static_cast<long>(::getpid())) return true;  // nothing written yet
    return ::kill(static_cast<pid_t>(value), 0) != 0 && errno == ESRCH;
  }
  return false;
}

void remove_stale_temporaries(const fs::path& root) {
  std::vector<fs::path> stale;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(root, ec); !ec && it != fs::end(it);
       it.increment(ec)) {
    if (stale_temporary(it->path().filename().string())) {
      stale.push_back(it->path());
      if (it->is_directory()) it.disable_recursion_pending();
    }
  }
  for (const fs::path& p : stale) fs::remove_all(p, ec);
}

}  // namespace

std::vector<Job> select_jobs(const CampaignSpec& spec, const std::vector<std::string>& only) {
  std::vector<Job> jobs = campaign_jobs(spec);
  if (only.empty()) return jobs;
  std::vector<Job> chosen;
  for (const std::string& name : only) {
    const auto it =
        std::find_if(jobs.begin(), jobs.end(), [&](const Job& j) { return job_label(j) == name; });
    if (it == jobs.end()) {
      throw InputError(fmt::format(
          "--job {}: not a job of campaign {} (names: eta_E/config_C/theta_T/dem, .../fem, "
          ".../fem_ecn_V)",
          name, spec.name));
    }
    if (std::none_of(chosen.begin(), chosen.end(),
                     [&](const Job& j) { return j.index == it->index; })) {
      chosen.push_back(*it);
    }
  }
  std::sort(chosen.begin(), chosen.end(),
            [](const Job& a, const Job& b) { return a.index < b.index; });
  return chosen;
}

RunnerSummary run_campaign(const CampaignSpec& spec, const RunnerOptions& options_in) {
  RunnerOptions options = options_in;
  if (options.executable.empty()) options.executable = fs::read_symlink("/proc/self/exe");
  if (options.threads < 1) throw InputError("-j: must be >= 1");
  if (options.ranks < 1 || options.rank < 0 || options.rank >= options.ranks) {
    throw InputError(fmt::format("rank {} of {}: invalid", options.rank, options.ranks));
  }
  const std::vector<Job> jobs = select_jobs(spec, options.only);
  record_spec(spec, options.output);
  remove_stale_temporaries(options.output);

  const auto job_dir = [&](const Job& j) { return job_directory(options.output, j); };
  RunnerSummary summary;
  summary.jobs = static_cast<int>(jobs.size());
  std::vector<const Job*> pending;
  int mine_done = 0;
  for (const Job& j : jobs) {
    if (j.index % options.ranks != options.rank) continue;
    ++summary.mine;
    bool ok = false;
    if (job_finished(job_dir(j), &ok) && (ok || !options.retry_failed)) {
      ++mine_done;
    } else {
      pending.push_back(&j);
    }
  }
  summary.skipped = mine_done;

  const std::string prefix =
      options.ranks > 1 ? fmt::format("campaign[rank {}]: ", options.rank) : "campaign: ";
  ProgressDisplay progress(summary.mine, mine_done, prefix);
  CampaignExecution execution(spec, options);
  std::atomic<std::size_t> next{0};
  std::atomic<int> succeeded{0}, failed{0};
  // An error of the campaign itself (not of a run: a disk that filled up under done.json)
  // stops every worker and is rethrown here, never terminates the process from a thread.
  std::mutex error_mutex;
  std::exception_ptr error;
  const auto worker = [&] {
    for (;;) {
      const std::size_t k = next.fetch_add(1);
      if (k >= pending.size()) return;
      const Job& job = *pending[k];
      const auto start = std::chrono::steady_clock::now();
      bool ok = false;
      try {
        ok = execution.run_job(job);
      } catch (...) {
        const std::lock_guard lock(error_mutex);
        if (!error) error = std::current_exception();
        next.store(pending.size());
        return;
      }
      (ok ? succeeded : failed).fetch_add(1);
      progress.job_finished(
          job_label(job), ok,
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
  };
  {
    std::vector<std::jthread> threads;
    const int n = std::min<int>(options.threads, std::max<std::size_t>(pending.size(), 1));
    for (int t = 0; t < n; ++t) threads.emplace_back(worker);
  }
  progress.finish();
  if (error) std::rethrow_exception(error);
  summary.succeeded = succeeded;
  summary.failed = failed;

  if (options.rank == 0 && options.ranks > 1) {
    bool announced = false;
    for (;;) {
      int missing = 0;
      for (const Job& j : jobs) missing += job_finished(job_dir(j)) ? 0 : 1;
      if (missing == 0) break;
      if (!announced) {
        std::fprintf(stderr, "%swaiting for %d jobs of other ranks\n", prefix.c_str(), missing);
        announced = true;
      }
      std::this_thread::sleep_for(std::chrono::duration<double>(options.wait_poll_seconds));
    }
  }
  if (options.rank == 0) remove_leftover_partials(spec, options.output);
  return summary;
}

}  // namespace cellbreak::compare
