#include "cellbreak/compare/campaign_layout.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <system_error>

namespace cellbreak::compare {

std::string run_label(const RunKey& run) {
  return fmt::format("eta_{}/config_{}/theta_{}", run.eta, run.configuration, run.theta_deg);
}

std::filesystem::path job_directory(const std::filesystem::path& root, const Job& job) {
  return run_directory(root, job.run) / job.directory_name;
}

std::string job_label(const Job& job) {
  return run_label(job.run) + "/" + job.directory_name;
}

std::filesystem::path run_directory(const std::filesystem::path& root, const RunKey& run) {
  return root / fmt::format("eta_{}", run.eta) / fmt::format("config_{}", run.configuration) /
         fmt::format("theta_{}", run.theta_deg);
}

void install_directory(const std::filesystem::path& made, const std::filesystem::path& target,
                       const std::string& marker) {
  namespace fs = std::filesystem;
  std::error_code error;
  fs::rename(made, target, error);  // rename(2) refuses a non-empty target: no mixed contents
  if (!error) return;
  if (!fs::exists(target)) {
    fs::rename(made, target);  // the error was not a rival's directory: report it
    return;
  }
  if (fs::exists(target / marker) || !fs::exists(made / marker)) {
    fs::remove_all(made);
    return;
  }
  const fs::path failed = target.string() + fmt::format(".failed.{}", ::getpid());
  fs::rename(target, failed, error);
  if (!error) fs::rename(made, target, error);
  fs::remove_all(failed);
  if (error && !fs::exists(target / marker)) {
    throw fs::filesystem_error("install_directory", made, target, error);
  }
  fs::remove_all(made);
}

std::vector<RunKey> campaign_runs(const CampaignSpec& spec) {
  std::vector<RunKey> runs;
  for (double eta : spec.eta) {
    for (int c = 0; c < spec.configurations; ++c) {
      for (double theta : spec.theta_deg) runs.push_back({eta, c, theta});
    }
  }
  return runs;
}

std::vector<Job> campaign_jobs(const CampaignSpec& spec) {
  std::vector<Job> jobs;
  for (const RunKey& run : campaign_runs(spec)) {
    for (const std::string& method : spec.methods) {
      if (method == "dem") {
        jobs.push_back({static_cast<int>(jobs.size()), run, "dem", 0.0, true, "dem"});
        continue;
      }
      if (!fem_runs_at(spec, run.eta, run.theta_deg)) continue;
      if (run.configuration >= fem_configurations(spec)) continue;
      if (spec.fem_young_over_cn.empty()) {
        jobs.push_back({static_cast<int>(jobs.size()), run, "fem", 0.0, true, "fem"});
      }
      for (std::size_t k = 0; k < spec.fem_young_over_cn.size(); ++k) {
        const double v = spec.fem_young_over_cn[k];
        if (k > 0 && run.configuration >= sweep_configurations(spec)) continue;
        jobs.push_back({static_cast<int>(jobs.size()), run, "fem", v, k == 0,
                        k == 0 ? std::string("fem") : fmt::format("fem_ecn_{}", v)});
      }
      if (spec.fem_rigid) {
        jobs.push_back({static_cast<int>(jobs.size()), run, "fem", 0.0, false, "fem_rigid", true});
      }
    }
  }
  return jobs;
}

}  // namespace cellbreak::compare
