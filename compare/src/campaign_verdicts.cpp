// The cross-method metrics of a campaign and every verdict made on it.
#include <cmath>

#include <fmt/format.h>

#include "cellbreak/compare/campaign_analysis.hpp"

namespace cellbreak::compare {

namespace {

double mean_strength(const EtaCurves& e, const std::string& method, std::size_t k) {
  const MethodCurve* m = e.find(method);
  return m != nullptr ? m->curve[k].sigma_yy_over_cn.mean : kMissing;
}

double ratio_of(double fem, double dem) {
  return (std::isfinite(dem) && dem > 0 && std::isfinite(fem)) ? fem / dem : kMissing;
}

std::size_t theta_index(const CampaignSpec& spec, double theta) {
  std::size_t k = 0;
  while (k < spec.theta_deg.size() && spec.theta_deg[k] != theta) ++k;
  return k;
}

// The limit of one (eta, theta) from its sweep points; without a sweep, the ratio of the
// one FEM run (the sample's own E) is what is left to judge.
StrengthRatioLimit ratio_limit(const CampaignSummary& s, const StrengthRatio& primary) {
  StrengthRatioLimit l;
  l.eta = primary.eta;
  l.theta_deg = primary.theta_deg;
  std::vector<RatioSample> samples;
  for (const SweepPoint& p : s.fem_sweep) {
    if (p.eta == l.eta && p.theta_deg == l.theta_deg && std::isfinite(p.ratio)) {
      samples.push_back({p.young_over_cn, p.ratio});
    }
  }
  l.fit = extrapolate_to_rigid(samples);
  if (l.fit.has_limit()) {
    l.basis = "limit";
    l.judged = l.fit.limit;
  } else if (l.fit.points == 1) {
    l.basis = "one E/Cn";
    l.judged = l.fit.stiffest_ratio;
    l.judged_young_over_cn = l.fit.stiffest_young_over_cn;
  } else if (s.spec.fem_young_over_cn.empty() && std::isfinite(primary.ratio)) {
    l.basis = "one E/Cn";
    l.judged = primary.ratio;
    l.judged_young_over_cn = 0.0;
  } else {
    l.basis = "no E/Cn point";
  }
  return l;
}

std::string limit_check(const StrengthRatioLimit& l) {
  if (l.basis == "limit") return "FEM/DEM strength ratio, E/Cn -> inf";
  if (l.basis == "one E/Cn") {
    return l.judged_young_over_cn > 0
               ? fmt::format("FEM/DEM strength ratio at E/Cn {} (one E/Cn: no limit)",
                             l.judged_young_over_cn)
               : std::string("FEM/DEM strength ratio at the sample's E (no E/Cn sweep: no limit)");
  }
  return "FEM/DEM strength ratio (no E/Cn point with a strength: no limit)";
}

double critical_angle_of(const EtaCurves& e, const std::string& method) {
  const MethodCurve* m = e.find(method);
  return m != nullptr ? m->theta_c.theta_c : kMissing;
}

}  // namespace

Verdict verdict(const std::string& check, const std::string& where, double value, double target,
                double tolerance) {
  const bool passed = std::isfinite(value) && std::abs(value - target) <= tolerance;
  return {check, where, value, target, tolerance, passed};
}

void add_cross_method_metrics(CampaignSummary& s) {
  if (s.spec.methods.size() != 2) return;
  for (const EtaCurves& e : s.per_eta) {
    for (std::size_t k = 0; k < s.spec.theta_deg.size(); ++k) {
      const double d = mean_strength(e, "dem", k), f = mean_strength(e, "fem", k);
      s.strength_ratio.push_back({e.eta, s.spec.theta_deg[k], ratio_of(f, d)});
    }
  }
  // Every sweep point against the same DEM mean (runs with a failure only on both sides).
  for (SweepPoint& p : s.fem_sweep) {
    for (const EtaCurves& e : s.per_eta) {
      const std::size_t k = theta_index(s.spec, p.theta_deg);
      if (e.eta == p.eta && k < s.spec.theta_deg.size()) {
        p.ratio = ratio_of(p.sigma_yy_over_cn.mean, mean_strength(e, "dem", k));
      }
    }
  }
  for (const StrengthRatio& r : s.strength_ratio)
    s.strength_ratio_limit.push_back(ratio_limit(s, r));
  for (const EtaCurves& e : s.per_eta) {
    const double d = critical_angle_of(e, "dem"), f = critical_angle_of(e, "fem");
    s.theta_c_difference.push_back({e.eta, d, f, f - d});
  }
}

void add_verdicts(CampaignSummary& s) {
  const Tolerances& tol = s.spec.tolerances;
  // The headline: the ratio as E/Cn -> inf (the finite-E ratios are information only), and
  // with three or more E/Cn points the extrapolation's uncertainty within the same tolerance.
  s.headline_passed = !s.strength_ratio_limit.empty();
  for (const StrengthRatioLimit& l : s.strength_ratio_limit) {
    const std::string where = fmt::format("eta {} theta {}", l.eta, l.theta_deg);
    s.verdicts.push_back(verdict(limit_check(l), where, l.judged, 1.0, tol.strength_ratio));
    s.headline_passed = s.headline_passed && s.verdicts.back().passed;
    if (l.fit.has_uncertainty()) {
      s.verdicts.push_back(verdict("E/Cn -> inf limit uncertainty", where, l.fit.uncertainty, 0.0,
                                   tol.strength_ratio));
      s.headline_passed = s.headline_passed && s.verdicts.back().passed;
    }
  }
  for (const ThetaCDifference& d : s.theta_c_difference) {
    // theta_c of a flat (eta = 1) curve is noise: it is reported, not judged.
    if (d.eta > 1) {
      s.verdicts.push_back(verdict("theta_c FEM - DEM (deg)", fmt::format("eta {}", d.eta),
                                   d.difference, 0.0, tol.theta_c_deg));
      s.verdicts.back().in_verdict = false;  // at the first E/Cn: elastic cells, not the limit
    }
  }
  for (const std::string& method : s.spec.methods) {
    for (const EtaCurves& e : s.per_eta) {
      if (e.eta != 1.0) continue;
      s.verdicts.push_back(verdict("Hiramatsu sigma_c/Cn at eta 1", method,
                                   e.find(method)->hiramatsu_sigma_c_over_cn.mean, 1.0,
                                   tol.hiramatsu_eta1));
      s.verdicts.back().in_verdict = false;  // the paper's observation, beside the verdict
    }
  }
  // A run without failure (step budget spent in equilibrium) has no strength to compare.
  for (const std::string& method : s.spec.methods) {
    int count = 0;
    for (const EtaCurves& e : s.per_eta) count += e.find(method)->runs_without_failure;
    // The FEM's sweep holds every E/Cn, the one compared with DEM included.
    if (method == "fem" && !s.fem_sweep.empty()) {
      count = 0;
      for (const SweepPoint& p : s.fem_sweep) count += p.runs_without_failure;
    }
    if (count > 0) {
      s.verdicts.push_back(verdict("every run failed within its budget", method, count, 0, 0));
    }
  }
  if (s.failed > 0) s.verdicts.push_back(verdict("every run finished", "campaign", s.failed, 0, 0));
  s.all_passed = !s.verdicts.empty();
  for (const Verdict& v : s.verdicts) s.all_passed = s.all_passed && v.passed;
  // One method: no headline; the verdict is then the run checks alone.
  s.verdict_passed = s.strength_ratio_limit.empty() ? !s.verdicts.empty() : s.headline_passed;
  for (const Verdict& v : s.verdicts) {
    if (v.in_verdict) s.verdict_passed = s.verdict_passed && v.passed;
  }
}

}  // namespace cellbreak::compare
