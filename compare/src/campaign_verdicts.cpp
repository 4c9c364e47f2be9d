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
      const double ratio = (std::isfinite(d) && d > 0 && std::isfinite(f)) ? f / d : kMissing;
      s.strength_ratio.push_back({e.eta, s.spec.theta_deg[k], ratio});
    }
  }
  for (const EtaCurves& e : s.per_eta) {
    const double d = critical_angle_of(e, "dem"), f = critical_angle_of(e, "fem");
    s.theta_c_difference.push_back({e.eta, d, f, f - d});
  }
}

void add_verdicts(CampaignSummary& s) {
  const Tolerances& tol = s.spec.tolerances;
  for (const StrengthRatio& r : s.strength_ratio) {
    s.verdicts.push_back(verdict("FEM/DEM strength ratio",
                                 fmt::format("eta {} theta {}", r.eta, r.theta_deg), r.ratio, 1.0,
                                 tol.strength_ratio));
  }
  for (const ThetaCDifference& d : s.theta_c_difference) {
    // theta_c of a flat (eta = 1) curve is noise: it is reported, not judged.
    if (d.eta > 1) {
      s.verdicts.push_back(verdict("theta_c FEM - DEM (deg)", fmt::format("eta {}", d.eta),
                                   d.difference, 0.0, tol.theta_c_deg));
    }
  }
  for (const std::string& method : s.spec.methods) {
    for (const EtaCurves& e : s.per_eta) {
      if (e.eta != 1.0) continue;
      s.verdicts.push_back(verdict("Hiramatsu sigma_c/Cn at eta 1", method,
                                   e.find(method)->hiramatsu_sigma_c_over_cn.mean, 1.0,
                                   tol.hiramatsu_eta1));
    }
  }
  // A run without failure (step budget spent in equilibrium) has no strength to compare.
  for (const std::string& method : s.spec.methods) {
    int count = 0;
    for (const EtaCurves& e : s.per_eta) count += e.find(method)->runs_without_failure;
    if (count > 0) {
      s.verdicts.push_back(verdict("every run failed within its budget", method, count, 0, 0));
    }
  }
  if (s.failed > 0) s.verdicts.push_back(verdict("every run finished", "campaign", s.failed, 0, 0));
  s.all_passed = !s.verdicts.empty();
  for (const Verdict& v : s.verdicts) s.all_passed = s.all_passed && v.passed;
}

}  // namespace cellbreak::compare
