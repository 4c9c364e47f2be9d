#include "cellbreak/compare/limit_referee.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <tuple>

#include <fmt/format.h>

#include "cellbreak/compare/campaign_analysis.hpp"
#include "cellbreak/meshes/limit_result.hpp"

namespace cellbreak::compare {

namespace fs = std::filesystem;

namespace {

// The last line of a limit's stderr, for the reason a limit file is missing.
std::string last_error_line(const fs::path& dir) {
  std::ifstream in(dir / "stderr.log");
  std::string line, last;
  while (std::getline(in, line)) {
    if (!line.empty()) last = line;
  }
  return last.empty() ? std::string("not computed") : last;
}

struct LimitRead {
  std::string status;
  double sigma_yy_over_cn = kMissing;
  int contacts = 0;
};

LimitRead read_limit(const fs::path& dir) {
  LimitRead out;
  if (!fs::exists(dir)) {
    out.status = "not computed";
    return out;
  }
  if (!fs::exists(dir / "result.json")) {
    out.status = last_error_line(dir);
    return out;
  }
  try {
    const meshes::LimitResult r = meshes::read_limit_result(dir / "result.json");
    out.status = r.status;
    out.contacts = static_cast<int>(r.contacts.size());
    if (r.status == "optimal") out.sigma_yy_over_cn = r.sigma_yy_over_cn;
  } catch (const std::exception& e) {
    out.status = e.what();
  }
  return out;
}

double ratio_or_missing(double fc, double limit, bool has_failure) {
  return has_failure && std::isfinite(limit) && limit > 0.0 ? fc / limit : kMissing;
}

}  // namespace

bool refereed(const LoadedRun& r, const CampaignSpec& spec) {
  if (!r.ok) return false;
  if (r.job.method == "fem" && spec.fem_rigid) return rigid_primary(r.job);
  return r.job.primary;
}

double limit_excess_tolerance(const std::string& method) {
  return method == "dem" ? 0.03 : 0.02;
}

RunLimit load_run_limit(const fs::path& job_dir, const fs::path& run_dir, double sigma_yy_over_cn,
                        bool has_failure) {
  RunLimit l;
  const LimitRead own = read_limit(job_dir / kRunLimitDirectory);
  l.status = own.status;
  l.sigma_yy_over_cn = own.sigma_yy_over_cn;
  l.contacts = own.contacts;
  if (own.status == "not computed" && fs::exists(job_dir / "result.json")) {
    l.status = "no platen contacts";  // the run recorded none (a result before version 3)
  }
  const LimitRead initial = read_limit(run_dir / kInitialLimitDirectory);
  l.initial_status = initial.status;
  l.initial_sigma_yy_over_cn = initial.sigma_yy_over_cn;
  l.initial_contacts = initial.contacts;
  l.fc_over_limit = ratio_or_missing(sigma_yy_over_cn, l.sigma_yy_over_cn, has_failure);
  l.fc_over_initial_limit =
      ratio_or_missing(sigma_yy_over_cn, l.initial_sigma_yy_over_cn, has_failure);
  l.lower_bound_over_initial_limit =
      ratio_or_missing(sigma_yy_over_cn, l.initial_sigma_yy_over_cn, !has_failure);
  return l;
}

void add_limit_referee(CampaignSummary& s) {
  std::map<std::tuple<double, double>, LimitRefereePoint> points;
  std::map<std::string, std::vector<std::string>> above_runs;  // by method
  for (const LoadedRun& r : s.runs) {
    if (!refereed(r, s.spec)) continue;
    const std::string& method = r.job.method;
    LimitRefereePoint& p = points[{r.job.run.eta, r.job.run.theta_deg}];
    p.eta = r.job.run.eta;
    p.theta_deg = r.job.run.theta_deg;
    p.above[method] += 0;
    p.above_after_rupture[method] += 0;
    if (r.limit.fc_over_limit > 1.0 + limit_excess_tolerance(method)) {
      if (r.limit.bonds_broken_before_fc > 0) {
        ++p.above_after_rupture[method];
      } else {
        ++p.above[method];
        above_runs[method].push_back(r.label);
      }
    }
  }
  for (auto& [key, p] : points) {
    for (const auto& [method, count] : p.above) {
      std::vector<double> own, initial;
      for (const LoadedRun& r : s.runs) {
        if (!refereed(r, s.spec) || r.job.method != method || r.job.run.eta != p.eta ||
            r.job.run.theta_deg != p.theta_deg) {
          continue;
        }
        own.push_back(r.limit.fc_over_limit);
        initial.push_back(r.limit.fc_over_initial_limit);
      }
      p.fc_over_limit[method] = stats_of(own);
      p.fc_over_initial_limit[method] = stats_of(initial);
    }
    const auto dem = p.fc_over_limit.find("dem"), fem = p.fc_over_limit.find("fem");
    if (dem != p.fc_over_limit.end() && fem != p.fc_over_limit.end() &&
        std::isfinite(dem->second.mean) && std::isfinite(fem->second.mean)) {
      p.farther =
          std::abs(fem->second.mean - 1.0) > std::abs(dem->second.mean - 1.0) ? "fem" : "dem";
    }
    s.limit_referee.push_back(p);
  }
  for (const std::string& method : s.spec.methods) {
    const int above = static_cast<int>(above_runs[method].size());
    Verdict v = verdict(fmt::format("runs that broke no bond before Fc above their limit load by "
                                    "more than {:g} %",
                                    100.0 * limit_excess_tolerance(method)),
                        method, above, 0.0, 0.0);
    v.in_verdict = false;
    s.all_passed = s.all_passed && v.passed;
    s.verdicts.push_back(v);
  }
}

}  // namespace cellbreak::compare
