#include "cellbreak/compare/campaign_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <numbers>

#include <fmt/format.h>

#include "cellbreak/compare/campaign_layout.hpp"
#include "cellbreak/compare/campaign_runner.hpp"
#include "cellbreak/compare/critical_angle.hpp"
#include "cellbreak/compare/run_analysis.hpp"
#include "cellbreak/compare/weibull_fit.hpp"
#include "cellbreak/meshes/result_io.hpp"

namespace cellbreak::compare {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// JSON has no NaN: missing values are null.
json number_or_null(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}

struct Stats {
  double mean = kNaN;
  double std = kNaN;  // sample standard deviation (0 for one value)
  int n = 0;
};

Stats stats_of(const std::vector<double>& v) {
  Stats s;
  std::vector<double> x;
  for (double e : v) {
    if (std::isfinite(e)) x.push_back(e);
  }
  s.n = static_cast<int>(x.size());
  if (x.empty()) return s;
  double sum = 0;
  for (double e : x) sum += e;
  s.mean = sum / s.n;
  double ss = 0;
  for (double e : x) ss += (e - s.mean) * (e - s.mean);
  s.std = s.n > 1 ? std::sqrt(ss / (s.n - 1)) : 0.0;
  return s;
}

json stats_json(const Stats& s) {
  return {{"mean", number_or_null(s.mean)}, {"std", number_or_null(s.std)}, {"n", s.n}};
}

// Axial mean of directions in degrees (period 180), in [0, 180).
double axial_mean_deg(const std::vector<double>& deg) {
  double c = 0, s = 0;
  int n = 0;
  for (double d : deg) {
    if (!std::isfinite(d)) continue;
    c += std::cos(2 * d * std::numbers::pi / 180);
    s += std::sin(2 * d * std::numbers::pi / 180);
    ++n;
  }
  if (n == 0) return kNaN;
  double m = 0.5 * std::atan2(s, c) * 180 / std::numbers::pi;
  if (m < 0) m += 180;
  return m;
}

json weibull_json(const std::vector<double>& strengths) {
  std::vector<double> s;
  for (double v : strengths) {
    if (std::isfinite(v) && v > 0) s.push_back(v);
  }
  json j{{"n", static_cast<int>(s.size())}};
  if (s.size() < 2) {
    j["least_squares"] = nullptr;
    j["maximum_likelihood"] = nullptr;
    return j;
  }
  std::sort(s.begin(), s.end());
  const auto ls = weibull_least_squares(s);
  const auto ml = weibull_maximum_likelihood(s);
  j["least_squares"] = {{"m", number_or_null(ls.m)},
                        {"sigma0_over_cn", number_or_null(ls.sigma0)},
                        {"r_squared", number_or_null(ls.r_squared)}};
  j["maximum_likelihood"] = {{"m", number_or_null(ml.m)},
                             {"m_unbiased", number_or_null(ml.m_unbiased)},
                             {"sigma0_over_cn", number_or_null(ml.sigma0)}};
  j["sorted_strengths"] = s;
  j["survival"] = weibull_survival_estimates(static_cast<int>(s.size()));
  return j;
}

struct LoadedRun {
  Job job;
  bool ok = false;
  std::string error;
  RunAnalysis analysis;
  std::string pvd;  // relative to the campaign directory, "" if none
};

double get_or_nan(const json& j, const char* key) {
  return j.contains(key) && j[key].is_number() ? j[key].get<double>() : kNaN;
}

json verdict(const std::string& check, const std::string& where, double value, double target,
             double tolerance) {
  const bool passed = std::isfinite(value) && std::abs(value - target) <= tolerance;
  return {{"check", check},   {"where", where},         {"value", number_or_null(value)},
          {"target", target}, {"tolerance", tolerance}, {"passed", passed}};
}

}  // namespace

json analyse_campaign(const CampaignSpec& spec, const fs::path& root) {
  const std::vector<Job> jobs = campaign_jobs(spec);
  std::vector<LoadedRun> runs;
  json failed = json::array();
  json run_list = json::array();
  for (const Job& job : jobs) {
    LoadedRun r;
    r.job = job;
    const fs::path dir = run_directory(root, job.run) / job.directory_name;
    bool ok = false;
    if (!job_finished(dir, &ok)) {
      r.error = "not run";
    } else if (!ok) {
      std::ifstream in(dir / kDoneMarker);
      const json done = json::parse(in);
      r.error = done.value("error", std::string("failed"));
    } else {
      try {
        const meshes::Result result = meshes::read_result(dir / "result.json");
        r.analysis = analyse_run(result, spec.bin_width_deg);
        r.ok = true;
        if (!result.pvd.empty() && fs::exists(dir / result.pvd)) {
          r.pvd = fs::relative(dir / result.pvd, root).generic_string();
        }
      } catch (const std::exception& e) {
        r.error = e.what();
      }
    }
    const std::string label = run_label(job.run) + "/" + job.directory_name;
    if (!r.ok) failed.push_back({{"job", label}, {"error", r.error}});
    json entry{{"job", label},
               {"run", run_label(job.run)},
               {"eta", job.run.eta},
               {"configuration", job.run.configuration},
               {"theta_deg", job.run.theta_deg},
               {"method", job.method},
               {"primary", job.primary},
               {"young_over_cn", job.young_over_cn},
               {"ok", r.ok},
               {"pvd", r.pvd}};
    if (r.ok) entry["analysis"] = run_analysis_to_json(r.analysis);
    run_list.push_back(entry);
    runs.push_back(std::move(r));
  }

  json summary;
  summary["format"] = kSummaryFormat;
  summary["version"] = 1;
  summary["campaign"] = campaign_to_json(spec);
  summary["counts"] = {{"jobs", static_cast<int>(jobs.size())},
                       {"ok", static_cast<int>(jobs.size() - failed.size())},
                       {"failed", static_cast<int>(failed.size())}};
  summary["failed_runs"] = failed;
  summary["runs"] = run_list;

  // Per eta, method: curves against theta.
  const auto value_of = [&](const LoadedRun& r, const char* key) {
    return get_or_nan(run_analysis_to_json(r.analysis), key);
  };
  std::map<std::string, std::map<double, CriticalAngleEstimate>> theta_c;  // method -> eta
  std::map<std::string, std::map<std::pair<double, double>, double>> mean_strength;
  json per_eta = json::array();
  std::map<std::string, std::vector<double>> pooled;
  for (double eta : spec.eta) {
    json e{{"eta", eta}};
    for (const std::string& method : spec.methods) {
      json m;
      std::vector<std::vector<double>> table(spec.configurations,
                                             std::vector<double>(spec.theta_deg.size(), kNaN));
      std::vector<double> all, sigma_c;
      int without_failure = 0;
      json curves = json::array();
      for (std::size_t k = 0; k < spec.theta_deg.size(); ++k) {
        const double theta = spec.theta_deg[k];
        std::map<std::string, std::vector<double>> v;
        int point_without_failure = 0;
        for (const LoadedRun& r : runs) {
          if (!r.ok || r.job.method != method || !r.job.primary || r.job.run.eta != eta ||
              r.job.run.theta_deg != theta) {
            continue;
          }
          // A run that never lost equilibrium has no strength, only a lower bound: it is
          // counted, not averaged.
          if (!r.analysis.peak_found) {
            ++point_without_failure;
            continue;
          }
          const double s = r.analysis.sigma_yy_over_cn;
          table[r.job.run.configuration][k] = s;
          all.push_back(s);
          sigma_c.push_back(r.analysis.sigma_c_over_cn);
          for (const char* key :
               {"sigma_yy_over_cn", "sigma_c_over_cn", "z_star", "a_c", "a_l", "a_fn", "a_ft",
                "theta_c_deg", "theta_l_deg", "theta_fn_deg", "theta_ft_deg", "sigma_th_yy_over_cn",
                "sigma_exact_yy_over_cn", "fragmentation_energy_over_gc_b", "mean_f_n",
                "mean_branch_length"}) {
            v[key].push_back(value_of(r, key));
          }
          v["anisotropy_term"].push_back(r.analysis.model.anisotropy_term);
        }
        json point{{"theta_deg", theta}, {"runs_without_failure", point_without_failure}};
        without_failure += point_without_failure;
        for (const auto& [key, values] : v) {
          if (key.rfind("theta_", 0) == 0) {
            point[key] = number_or_null(axial_mean_deg(values));
          } else {
            point[key] = stats_json(stats_of(values));
          }
        }
        if (v.empty()) point["sigma_yy_over_cn"] = stats_json(Stats{});
        mean_strength[method][{eta, theta}] = stats_of(v["sigma_yy_over_cn"]).mean;
        curves.push_back(point);
      }
      m["curve"] = curves;
      m["runs_without_failure"] = without_failure;
      const auto tc = critical_angle_with_bootstrap(spec.theta_deg, table);
      theta_c[method][eta] = tc;
      m["theta_c"] = {{"value", number_or_null(tc.theta_c)},
                      {"low", number_or_null(tc.low)},
                      {"high", number_or_null(tc.high)},
                      {"configurations", tc.configurations}};
      m["weibull"] = weibull_json(all);
      m["hiramatsu_sigma_c_over_cn"] = stats_json(stats_of(sigma_c));
      pooled[method].insert(pooled[method].end(), all.begin(), all.end());
      e[method] = m;
    }
    per_eta.push_back(e);
  }
  summary["per_eta"] = per_eta;
  json pooled_json;
  for (const auto& method : spec.methods) pooled_json[method] = weibull_json(pooled[method]);
  summary["pooled_weibull"] = pooled_json;

  // FEM E/Cn sweep: mean strength per (eta, theta, E/Cn).
  json sweep = json::array();
  for (double v : spec.fem_young_over_cn) {
    for (double eta : spec.eta) {
      for (double theta : spec.theta_deg) {
        std::vector<double> s;
        for (const LoadedRun& r : runs) {
          if (r.ok && r.job.method == "fem" && r.job.young_over_cn == v && r.job.run.eta == eta &&
              r.job.run.theta_deg == theta) {
            s.push_back(r.analysis.sigma_yy_over_cn);
          }
        }
        sweep.push_back({{"young_over_cn", v},
                         {"eta", eta},
                         {"theta_deg", theta},
                         {"sigma_yy_over_cn", stats_json(stats_of(s))}});
      }
    }
  }
  summary["fem_sweep"] = sweep;

  // Cross-method metrics and verdicts.
  json verdicts = json::array();
  json ratios = json::array(), theta_c_diff = json::array();
  const bool both = spec.methods.size() == 2;
  const Tolerances& tol = spec.tolerances;
  if (both) {
    for (double eta : spec.eta) {
      for (double theta : spec.theta_deg) {
        const double d = mean_strength["dem"][{eta, theta}];
        const double f = mean_strength["fem"][{eta, theta}];
        const double ratio = (std::isfinite(d) && d > 0 && std::isfinite(f)) ? f / d : kNaN;
        ratios.push_back({{"eta", eta}, {"theta_deg", theta}, {"ratio", number_or_null(ratio)}});
        verdicts.push_back(verdict("FEM/DEM strength ratio",
                                   fmt::format("eta {} theta {}", eta, theta), ratio, 1.0,
                                   tol.strength_ratio));
      }
    }
    for (double eta : spec.eta) {
      const double d = theta_c["dem"][eta].theta_c, f = theta_c["fem"][eta].theta_c;
      const double diff = f - d;
      theta_c_diff.push_back({{"eta", eta},
                              {"dem", number_or_null(d)},
                              {"fem", number_or_null(f)},
                              {"difference", number_or_null(diff)}});
      // theta_c of a flat (eta = 1) curve is noise: it is reported, not judged.
      if (eta > 1) {
        verdicts.push_back(verdict("theta_c FEM - DEM (deg)", fmt::format("eta {}", eta), diff, 0.0,
                                   tol.theta_c_deg));
      }
    }
  }
  for (const auto& method : spec.methods) {
    for (const json& e : per_eta) {
      if (e["eta"].get<double>() != 1.0) continue;
      const double h = get_or_nan(e[method]["hiramatsu_sigma_c_over_cn"], "mean");
      verdicts.push_back(
          verdict("Hiramatsu sigma_c/Cn at eta 1", method, h, 1.0, tol.hiramatsu_eta1));
    }
  }
  // A run without failure (step budget spent in equilibrium) has no strength to compare.
  for (const auto& method : spec.methods) {
    int count = 0;
    for (const json& e : per_eta) {
      if (e.contains(method)) count += e[method]["runs_without_failure"].get<int>();
    }
    if (count > 0) {
      verdicts.push_back({{"check", "every run failed within its budget"},
                          {"where", method},
                          {"value", count},
                          {"target", 0},
                          {"tolerance", 0},
                          {"passed", false}});
    }
  }
  if (!failed.empty()) {
    verdicts.push_back({{"check", "every run finished"},
                        {"where", "campaign"},
                        {"value", static_cast<int>(failed.size())},
                        {"target", 0},
                        {"tolerance", 0},
                        {"passed", false}});
  }
  summary["strength_ratio"] = ratios;
  summary["theta_c_difference"] = theta_c_diff;
  summary["verdicts"] = verdicts;
  bool all_passed = !verdicts.empty();
  for (const auto& v : verdicts) all_passed = all_passed && v["passed"].get<bool>();
  summary["all_passed"] = all_passed;

  // The paper's observations (docs/design.md, "The paper's results") beside ours.
  json obs = json::array();
  const auto per_eta_value = [&](double eta, const std::string& method,
                                 const std::function<double(const json&)>& f) {
    for (const json& e : per_eta) {
      if (e["eta"].get<double>() == eta && e.contains(method)) return f(e[method]);
    }
    return kNaN;
  };
  const auto curve_mean = [&](const json& m, const char* key) {
    std::vector<double> v;
    for (const auto& p : m["curve"]) {
      if (p.contains(key) && p[key].is_object()) v.push_back(get_or_nan(p[key], "mean"));
    }
    return stats_of(v).mean;
  };
  const double eta_max = spec.eta.back();
  for (const auto& method : spec.methods) {
    const auto add = [&](const std::string& what, const std::string& paper, double ours,
                         const std::string& ours_where) {
      obs.push_back({{"observation", what},
                     {"method", method},
                     {"paper", paper},
                     {"ours", number_or_null(ours)},
                     {"ours_where", ours_where}});
    };
    add("Hiramatsu sigma_c/Cn at eta = 1", "~1",
        per_eta_value(
            1, method,
            [](const json& m) { return get_or_nan(m["hiramatsu_sigma_c_over_cn"], "mean"); }),
        "eta 1, all theta");
    for (double eta : spec.eta) {
      if (eta <= 1) continue;
      add("theta_c (deg)", eta <= 2 ? "~30 at eta 2" : "~15 for eta > 2",
          theta_c[method][eta].theta_c, fmt::format("eta {}", eta));
    }
    add("theta of maximal strength (deg), largest eta", "90",
        per_eta_value(eta_max, method,
                      [&](const json& m) {
                        double best = kNaN, theta = kNaN;
                        for (const auto& p : m["curve"]) {
                          const double s = get_or_nan(p["sigma_yy_over_cn"], "mean");
                          if (std::isfinite(s) && (!std::isfinite(best) || s > best)) {
                            best = s;
                            theta = p["theta_deg"].get<double>();
                          }
                        }
                        return theta;
                      }),
        fmt::format("eta {}", eta_max));
    add("Weibull m (least squares) at eta = 1", "~2.5",
        per_eta_value(1, method,
                      [](const json& m) {
                        const auto& w = m["weibull"]["least_squares"];
                        return w.is_object() ? get_or_nan(w, "m") : kNaN;
                      }),
        "eta 1");
    {
      const auto& w = pooled_json[method]["least_squares"];
      add("Weibull m (least squares), all runs pooled", "~1.5",
          w.is_object() ? get_or_nan(w, "m") : kNaN, "all");
    }
    add("a'_c at eta = 1", "~0",
        per_eta_value(1, method, [&](const json& m) { return curve_mean(m, "a_c"); }), "eta 1");
    add("a'_c at the largest eta", "up to ~1.1 at eta 6",
        per_eta_value(eta_max, method, [&](const json& m) { return curve_mean(m, "a_c"); }),
        fmt::format("eta {}", eta_max));
    add("a'_l at the largest eta", "up to ~0.7 at eta 6",
        per_eta_value(eta_max, method, [&](const json& m) { return curve_mean(m, "a_l"); }),
        fmt::format("eta {}", eta_max));
    add("a'_fn at eta = 1", "~1.8",
        per_eta_value(1, method, [&](const json& m) { return curve_mean(m, "a_fn"); }), "eta 1");
    // Theta'_c and Theta'_l against the cells' long axis, which the sample rotation puts
    // at 90 - theta degrees (clockwise rotation, the paper's convention).
    for (const auto& [key, label] :
         {std::pair{"theta_c_deg", "Theta'_c"}, std::pair{"theta_l_deg", "Theta'_l"}}) {
      std::vector<double> distances;
      for (const json& e : per_eta) {
        if (e["eta"].get<double>() <= 1 || !e.contains(method)) continue;
        for (const auto& p : e[method]["curve"]) {
          if (!p.contains(key) || !p[key].is_number()) continue;
          const double t = p["theta_deg"].get<double>(), v = p[key].get<double>();
          const double d = std::fmod(std::abs(v - (90.0 - t)), 180.0);
          distances.push_back(std::min(d, 180.0 - d));
        }
      }
      add(fmt::format("mean axial distance of {} from the cells' axis 90 - theta (deg)", label),
          "~0 (follows pi/2 - theta)", stats_of(distances).mean, "eta > 1");
    }
    for (double eta : spec.eta) {
      add("anisotropy term A of eq:micro_model", "near its eta = 1 value",
          per_eta_value(eta, method,
                        [&](const json& m) { return curve_mean(m, "anisotropy_term"); }),
          fmt::format("eta {}", eta));
    }
    {
      std::vector<double> ratio, energy;
      for (const LoadedRun& r : runs) {
        if (!r.ok || r.job.method != method || !r.job.primary) continue;
        if (r.analysis.sigma_yy_over_cn > 0) {
          ratio.push_back(r.analysis.sigma_th_yy_over_cn / r.analysis.sigma_yy_over_cn);
        }
        energy.push_back(r.analysis.fragmentation_energy_over_gc_b);
      }
      add("sigma^th_yy / sigma_yy", "~1", stats_of(ratio).mean, "all runs");
      const Stats e = stats_of(energy);
      add("fragmentation energy / (2 gamma B): spread (std/mean)",
          "small (same for all eta, theta)", e.mean > 0 ? e.std / e.mean : kNaN, "all runs");
    }
  }
  summary["observations"] = obs;
  return summary;
}

json compare_pair(const fs::path& dem_dir, const fs::path& fem_dir, const Tolerances& tol,
                  double bin_width_deg) {
  const meshes::Result dem = meshes::read_result(dem_dir / "result.json");
  const meshes::Result fem = meshes::read_result(fem_dir / "result.json");
  const RunAnalysis a = analyse_run(dem, bin_width_deg), b = analyse_run(fem, bin_width_deg);
  json j;
  j["dem"] = run_analysis_to_json(a);
  j["fem"] = run_analysis_to_json(b);
  const double ratio = a.sigma_yy_over_cn > 0 ? b.sigma_yy_over_cn / a.sigma_yy_over_cn : kNaN;
  json verdicts = json::array();
  verdicts.push_back(verdict("FEM/DEM strength ratio", "pair", ratio, 1.0, tol.strength_ratio));
  if (std::abs(a.eta - 1.0) < 1e-12) {
    verdicts.push_back(verdict("Hiramatsu sigma_c/Cn at eta 1", "dem", a.sigma_c_over_cn, 1.0,
                               tol.hiramatsu_eta1));
    verdicts.push_back(verdict("Hiramatsu sigma_c/Cn at eta 1", "fem", b.sigma_c_over_cn, 1.0,
                               tol.hiramatsu_eta1));
  }
  bool all = true;
  for (const auto& v : verdicts) all = all && v["passed"].get<bool>();
  j["strength_ratio"] = number_or_null(ratio);
  j["verdicts"] = verdicts;
  j["all_passed"] = all;
  return j;
}

}  // namespace cellbreak::compare
