// The paper's observations (docs/design.md, "The paper's results") beside ours, per method.
#include <cmath>

#include <fmt/format.h>

#include "cellbreak/compare/campaign_analysis.hpp"

namespace cellbreak::compare {

namespace {

const MethodCurve* curve_at(const CampaignSummary& s, double eta, const std::string& method) {
  for (const EtaCurves& e : s.per_eta) {
    if (e.eta == eta) return e.find(method);
  }
  return nullptr;
}

// Mean over theta of a quantity's per-theta mean.
double mean_over_theta(const MethodCurve* m, Stats ThetaPoint::*quantity) {
  if (m == nullptr) return kMissing;
  std::vector<double> v;
  for (const ThetaPoint& p : m->curve) v.push_back((p.*quantity).mean);
  return stats_of(v).mean;
}

double theta_of_maximal_strength(const MethodCurve* m) {
  if (m == nullptr) return kMissing;
  double best = kMissing, theta = kMissing;
  for (const ThetaPoint& p : m->curve) {
    const double s = p.sigma_yy_over_cn.mean;
    if (std::isfinite(s) && (!std::isfinite(best) || s > best)) {
      best = s;
      theta = p.theta_deg;
    }
  }
  return theta;
}

double least_squares_m(const WeibullSummary* w) {
  return w != nullptr && w->least_squares ? w->least_squares->m : kMissing;
}

void add_run_observations(const CampaignSummary& s, const std::string& method,
                          std::vector<Observation>& out) {
  std::vector<double> ratio, energy;
  for (const LoadedRun& r : s.runs) {
    if (!r.ok || r.job.method != method || !r.job.primary) continue;
    if (r.analysis.sigma_yy_over_cn > 0) {
      ratio.push_back(r.analysis.sigma_th_yy_over_cn / r.analysis.sigma_yy_over_cn);
    }
    energy.push_back(r.analysis.fragmentation_energy_over_gc_b);
  }
  out.push_back({"sigma^th_yy / sigma_yy", method, "~1", stats_of(ratio).mean, "all runs"});
  const Stats e = stats_of(energy);
  out.push_back({"fragmentation energy / (2 gamma B): spread (std/mean)", method,
                 "small (same for all eta, theta)", e.mean > 0 ? e.std / e.mean : kMissing,
                 "all runs"});
}

void add_method_observations(const CampaignSummary& s, const std::string& method,
                             std::vector<Observation>& out) {
  const auto add = [&](std::string what, std::string paper, double ours, std::string where) {
    out.push_back({std::move(what), method, std::move(paper), ours, std::move(where)});
  };
  const double eta_max = s.spec.eta.back();
  const MethodCurve* at_1 = curve_at(s, 1, method);
  const MethodCurve* at_max = curve_at(s, eta_max, method);
  const std::string max_where = fmt::format("eta {}", eta_max);
  add("Hiramatsu sigma_c/Cn at eta = 1", "~1",
      at_1 != nullptr ? at_1->hiramatsu_sigma_c_over_cn.mean : kMissing, "eta 1, all theta");
  for (const EtaCurves& e : s.per_eta) {
    if (e.eta <= 1 || e.find(method) == nullptr) continue;
    add("theta_c (deg)", e.eta <= 2 ? "~30 at eta 2" : "~15 for eta > 2",
        e.find(method)->theta_c.theta_c, fmt::format("eta {}", e.eta));
  }
  add("theta of maximal strength (deg), largest eta", "90", theta_of_maximal_strength(at_max),
      max_where);
  add("Weibull m (least squares) at eta = 1", "~2.5",
      least_squares_m(at_1 != nullptr ? &at_1->weibull : nullptr), "eta 1");
  add("Weibull m (least squares), all runs pooled", "~1.5",
      least_squares_m(&s.pooled_weibull.at(method)), "all");
  add("a'_c at eta = 1", "~0", mean_over_theta(at_1, &ThetaPoint::a_c), "eta 1");
  add("a'_c at the largest eta", "up to ~1.1 at eta 6", mean_over_theta(at_max, &ThetaPoint::a_c),
      max_where);
  add("a'_l at the largest eta", "up to ~0.7 at eta 6", mean_over_theta(at_max, &ThetaPoint::a_l),
      max_where);
  add("a'_fn at eta = 1", "~1.8", mean_over_theta(at_1, &ThetaPoint::a_fn), "eta 1");
  for (const auto& [direction, label] : {std::pair{&ThetaPoint::theta_c_deg, "Theta'_c"},
                                         std::pair{&ThetaPoint::theta_l_deg, "Theta'_l"}}) {
    add(fmt::format("mean axial distance of {} from the cells' axis 90 - theta (deg)", label),
        "~0 (follows pi/2 - theta)", distance_from_cell_axis(s, method, direction), "eta > 1");
  }
  for (const EtaCurves& e : s.per_eta) {
    if (e.find(method) == nullptr) continue;
    add("anisotropy term A of eq:micro_model", "near its eta = 1 value",
        mean_over_theta(e.find(method), &ThetaPoint::anisotropy_term),
        fmt::format("eta {}", e.eta));
  }
  add_run_observations(s, method, out);
}

}  // namespace

std::vector<Observation> paper_observations(const CampaignSummary& s) {
  std::vector<Observation> out;
  for (const std::string& method : s.spec.methods) add_method_observations(s, method, out);
  return out;
}

// 90 - theta: the sample rotation is clockwise (the paper's convention).
double distance_from_cell_axis(const CampaignSummary& s, const std::string& method,
                               double ThetaPoint::*direction) {
  std::vector<double> distances;
  for (const EtaCurves& e : s.per_eta) {
    const MethodCurve* m = e.find(method);
    if (e.eta <= 1 || m == nullptr) continue;
    for (const ThetaPoint& p : m->curve) {
      const double v = p.*direction;
      if (!std::isfinite(v)) continue;
      const double d = std::fmod(std::abs(v - (90.0 - p.theta_deg)), 180.0);
      distances.push_back(std::min(d, 180.0 - d));
    }
  }
  return stats_of(distances).mean;
}

}  // namespace cellbreak::compare
