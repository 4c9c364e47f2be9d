#include "cellbreak/compare/reproduction_table.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include <fmt/format.h>

#include "cellbreak/compare/campaign_analysis.hpp"
#include "cellbreak/compare/campaign_summary.hpp"

namespace cellbreak::compare {

namespace {

// How a row's value is judged against the paper's.
struct Rule {
  enum Kind { Near, Below, Above } kind = Near;
  double target = 0;
  double tolerance = 0;  // Near only
};

std::string rule_text(const Rule& r) {
  switch (r.kind) {
    case Rule::Near:
      return fmt::format("abs(ours - {:g}) <= {:g}, or {:g} inside our 95 % interval", r.target,
                         r.tolerance, r.target);
    case Rule::Below:
      return fmt::format("ours < {:g}", r.target);
    case Rule::Above:
      return fmt::format("ours > {:g}", r.target);
  }
  return {};
}

void judge(ReproductionValue& v, const Rule& r) {
  if (v.status != "value") {
    v.verdict = v.status;
    return;
  }
  bool agrees = false;
  switch (r.kind) {
    case Rule::Near:
      agrees = std::abs(v.value - r.target) <= r.tolerance ||
               (v.has_interval && v.low <= r.target && r.target <= v.high);
      break;
    case Rule::Below:
      agrees = v.value < r.target;
      break;
    case Rule::Above:
      agrees = v.value > r.target;
      break;
  }
  v.verdict = agrees ? "agrees" : "differs";
}

ReproductionValue value_of(double x) {
  ReproductionValue v;
  v.status = std::isfinite(x) ? "value" : "not estimable";
  v.value = std::isfinite(x) ? x : 0;
  return v;
}

ReproductionValue with_spread(double x, double spread) {
  ReproductionValue v = value_of(x);
  if (v.status == "value" && std::isfinite(spread)) {
    v.spread = spread;
    v.has_spread = true;
  }
  return v;
}

ReproductionValue with_interval(double x, double low, double high) {
  ReproductionValue v = value_of(x);
  if (v.status == "value" && std::isfinite(low) && std::isfinite(high)) {
    v.low = low;
    v.high = high;
    v.has_interval = true;
  }
  return v;
}

const MethodCurve* curve_at(const CampaignSummary& s, double eta, const std::string& method) {
  for (const EtaCurves& e : s.per_eta) {
    if (e.eta == eta) return e.find(method);
  }
  return nullptr;
}

bool runs_method(const CampaignSummary& s, const std::string& method) {
  return std::find(s.spec.methods.begin(), s.spec.methods.end(), method) != s.spec.methods.end();
}

// Mean over theta of a quantity's per-theta means (NaN without any).
double mean_over_theta(const MethodCurve& m, Stats ThetaPoint::*q) {
  std::vector<double> v;
  for (const ThetaPoint& p : m.curve) v.push_back((p.*q).mean);
  return stats_of(v).mean;
}

// The theta point with the largest mean of q.
const ThetaPoint* maximum_of(const MethodCurve& m, Stats ThetaPoint::*q) {
  const ThetaPoint* best = nullptr;
  for (const ThetaPoint& p : m.curve) {
    if (std::isfinite((p.*q).mean) && (best == nullptr || (p.*q).mean > (best->*q).mean)) {
      best = &p;
    }
  }
  return best;
}

// Largest relative departure over eta of a per-eta value from its eta = 1 value.
double relative_variation(const CampaignSummary& s, const std::string& method,
                          const std::function<double(const MethodCurve&)>& of) {
  const MethodCurve* one = curve_at(s, 1, method);
  if (one == nullptr) return kMissing;
  const double base = of(*one);
  if (!std::isfinite(base) || base == 0) return kMissing;
  double worst = kMissing;
  for (const EtaCurves& e : s.per_eta) {
    const MethodCurve* m = e.find(method);
    if (m == nullptr || e.eta == 1) continue;
    const double d = std::abs(of(*m) / base - 1);
    if (std::isfinite(d) && !(worst >= d)) worst = d;
  }
  return worst;
}

// Mean over the curve of Z* <f'n> <l> (the prefactor of eq:micro_model, up to the cell size).
double prefactor(const MethodCurve& m) {
  std::vector<double> v;
  for (const ThetaPoint& p : m.curve) {
    v.push_back(p.z_star.mean * p.mean_f_n.mean * p.mean_branch_length.mean);
  }
  return stats_of(v).mean;
}

class RowBuilder {
 public:
  explicit RowBuilder(const CampaignSummary& s) : s_(s) {}

  // One row; `of` gives a method's value (called only for the methods the campaign runs).
  void add(std::string observation, std::string where, std::string paper, const Rule& rule,
           const std::function<ReproductionValue(const std::string&)>& of,
           std::string rule_override = "") {
    ReproductionRow row{std::move(observation),
                        std::move(where),
                        std::move(paper),
                        rule_override.empty() ? rule_text(rule) : std::move(rule_override),
                        {},
                        {}};
    for (auto [method, value] : {std::pair{"dem", &row.dem}, std::pair{"fem", &row.fem}}) {
      if (runs_method(s_, method)) *value = of(method);
      judge(*value, rule);
    }
    rows_.push_back(std::move(row));
  }
  // A row of one (eta, method) curve: "not run" where the method has no curve there.
  void add_at_eta(std::string observation, double eta, std::string paper, const Rule& rule,
                  const std::function<ReproductionValue(const MethodCurve&)>& of) {
    add(std::move(observation), fmt::format("eta {}", eta), std::move(paper), rule,
        [&](const std::string& method) {
          const MethodCurve* m = curve_at(s_, eta, method);
          return m != nullptr ? of(*m) : ReproductionValue{};
        });
  }
  std::vector<ReproductionRow> take() { return std::move(rows_); }

 private:
  const CampaignSummary& s_;
  std::vector<ReproductionRow> rows_;
};

void strength_rows(const CampaignSummary& s, RowBuilder& b) {
  b.add_at_eta("Hiramatsu sigma_c/Cn (+- std over runs)", 1, "~1",
               {Rule::Near, 1.0, s.spec.tolerances.hiramatsu_eta1}, [](const MethodCurve& m) {
                 return with_spread(m.hiramatsu_sigma_c_over_cn.mean,
                                    m.hiramatsu_sigma_c_over_cn.std);
               });
  for (double eta : s.spec.eta) {
    if (eta <= 1) continue;
    // The U-shape: weaker than the isotropic sample up to 70 deg, strongest at 90.
    b.add_at_eta(
        "strength below eta = 1 up to theta = 70: max over theta <= 70 of sigma_yy / "
        "mean sigma_yy(eta 1)",
        eta, "< 1", {Rule::Below, 1.0, 0}, [&](const MethodCurve& m) {
          const MethodCurve* one = curve_at(s, 1, m.method);
          const double base =
              one != nullptr ? mean_over_theta(*one, &ThetaPoint::sigma_yy_over_cn) : kMissing;
          double worst = kMissing;
          for (const ThetaPoint& p : m.curve) {
            const double r = p.sigma_yy_over_cn.mean / base;
            if (p.theta_deg <= 70 && std::isfinite(r) && !(worst >= r)) worst = r;
          }
          return value_of(worst);
        });
    b.add_at_eta("theta of maximal mean strength (deg)", eta, "90", {Rule::Near, 90.0, 5.0},
                 [](const MethodCurve& m) {
                   const ThetaPoint* p = maximum_of(m, &ThetaPoint::sigma_yy_over_cn);
                   return value_of(p != nullptr ? p->theta_deg : kMissing);
                 });
    const double paper = eta <= 2 ? 30.0 : 15.0;
    b.add_at_eta("theta_c (deg) [95 % bootstrap over configurations]", eta,
                 eta <= 2 ? "~30" : "~15 (falling from 30 at eta 2)",
                 {Rule::Near, paper, s.spec.tolerances.theta_c_deg}, [](const MethodCurve& m) {
                   // One configuration: every resample is the same, no interval.
                   return m.theta_c.configurations >= 2
                              ? with_interval(m.theta_c.theta_c, m.theta_c.low, m.theta_c.high)
                              : value_of(m.theta_c.theta_c);
                 });
  }
}

ReproductionValue least_squares_m(const WeibullSummary& w) {
  if (!w.least_squares) return value_of(kMissing);
  return with_interval(w.least_squares->m, w.intervals.least_squares.low,
                       w.intervals.least_squares.high);
}

ReproductionValue unbiased_mle_m(const WeibullSummary& w) {
  if (!w.maximum_likelihood) return value_of(kMissing);
  return with_interval(w.maximum_likelihood->m_unbiased, w.intervals.maximum_likelihood.low,
                       w.intervals.maximum_likelihood.high);
}

void weibull_rows(const CampaignSummary& s, RowBuilder& b) {
  const Rule at_one{Rule::Near, 2.5, 0.5};
  b.add_at_eta("Weibull m, least squares (the paper's fit) [95 % bootstrap]", 1, "~2.5", at_one,
               [](const MethodCurve& m) { return least_squares_m(m.weibull); });
  b.add_at_eta("Weibull m, unbiased MLE (ASTM C1239) [95 % bootstrap]", 1, "~2.5", at_one,
               [](const MethodCurve& m) { return unbiased_mle_m(m.weibull); });
  const double eta_max = s.spec.eta.back();
  b.add("Weibull m decreasing with eta: m(largest eta) / m(eta 1), least squares",
        fmt::format("eta {} / eta 1", eta_max), "< 1", {Rule::Below, 1.0, 0},
        [&](const std::string& method) {
          const MethodCurve* one = curve_at(s, 1, method);
          const MethodCurve* last = curve_at(s, eta_max, method);
          if (one == nullptr || last == nullptr) return ReproductionValue{};  // not run
          if (eta_max <= 1) return value_of(kMissing);                        // one eta: no trend
          const ReproductionValue a = least_squares_m(one->weibull);
          const ReproductionValue z = least_squares_m(last->weibull);
          return a.status == "value" && z.status == "value" ? value_of(z.value / a.value)
                                                            : value_of(kMissing);
        });
  b.add("Weibull m, least squares, every run pooled [95 % bootstrap]", "all eta, theta", "~1.5",
        {Rule::Near, 1.5, 0.3},
        [&](const std::string& method) { return least_squares_m(s.pooled_weibull.at(method)); });
}

void microstructure_rows(const CampaignSummary& s, RowBuilder& b) {
  const double eta_max = s.spec.eta.back();
  for (const auto& [what, q, paper, target, tolerance] :
       {std::tuple{"a'_c, max over theta (+- std over configurations)", &ThetaPoint::a_c,
                   "up to ~1.1 at eta 6", 1.1, 0.2},
        std::tuple{"a'_l, max over theta (+- std over configurations)", &ThetaPoint::a_l,
                   "up to ~0.7 at eta 6", 0.7, 0.15}}) {
    b.add_at_eta(
        what, eta_max, paper, {Rule::Near, target, tolerance}, [q = q](const MethodCurve& m) {
          const ThetaPoint* p = maximum_of(m, q);
          return p != nullptr ? with_spread((p->*q).mean, (p->*q).std) : value_of(kMissing);
        });
  }
  b.add_at_eta(
      "a'_fn, mean over theta", 1, "~1.8", {Rule::Near, 1.8, 0.3},
      [](const MethodCurve& m) { return value_of(mean_over_theta(m, &ThetaPoint::a_fn)); });
  for (const auto& [direction, label] : {std::pair{&ThetaPoint::theta_c_deg, "Theta'_c"},
                                         std::pair{&ThetaPoint::theta_l_deg, "Theta'_l"}}) {
    b.add(fmt::format("{} follows pi/2 - theta: mean axial distance from it (deg)", label),
          "eta > 1, every theta", "~0", {Rule::Near, 0.0, 10.0}, [&](const std::string& method) {
            return value_of(distance_from_cell_axis(s, method, direction));
          });
  }
  b.add(
      "anisotropy term A near its eta = 1 value: max over eta of abs(A/A(eta 1) - 1) (A: "
      "mean over theta)",
      "every eta", "~0", {Rule::Below, 0.15, 0}, [&](const std::string& method) {
        return value_of(relative_variation(s, method, [](const MethodCurve& m) {
          return mean_over_theta(m, &ThetaPoint::anisotropy_term);
        }));
      });
  b.add(
      "Z*, <f'n>, <l> carry the variation: max over eta of abs(P/P(eta 1) - 1), P = Z* "
      "<f'n> <l>, over the same for A",
      "every eta", "> 1 (P varies more than A)", {Rule::Above, 1.0, 0},
      [&](const std::string& method) {
        const double p = relative_variation(s, method, prefactor);
        const double a = relative_variation(s, method, [](const MethodCurve& m) {
          return mean_over_theta(m, &ThetaPoint::anisotropy_term);
        });
        return value_of(a > 0 ? p / a : kMissing);
      });
}

void run_rows(const CampaignSummary& s, RowBuilder& b) {
  const auto per_run = [&](const std::string& method,
                           const std::function<double(const RunAnalysis&)>& f) {
    std::vector<double> v;
    for (const LoadedRun& r : s.runs) {
      if (r.ok && r.job.method == method && r.job.primary && r.analysis.has_strength()) {
        v.push_back(f(r.analysis));
      }
    }
    return stats_of(v);
  };
  b.add("sigma^th_yy / sigma_yy (eq:micro_model; +- std over runs)", "all runs", "~1",
        {Rule::Near, 1.0, 0.1}, [&](const std::string& method) {
          const Stats r = per_run(method, [](const RunAnalysis& a) {
            return a.sigma_yy_over_cn > 0 ? a.sigma_th_yy_over_cn / a.sigma_yy_over_cn : kMissing;
          });
          return with_spread(r.mean, r.std);
        });
  b.add(
      "fragmentation energy about the same for every eta, theta: std/mean of the (eta, "
      "theta) means of energy/(2 gamma B)",
      "all (eta, theta)", "small", {Rule::Below, 0.2, 0}, [&](const std::string& method) {
        std::vector<double> means;
        for (const EtaCurves& e : s.per_eta) {
          const MethodCurve* m = e.find(method);
          if (m == nullptr) continue;
          for (const ThetaPoint& p : m->curve) {
            means.push_back(p.fragmentation_energy_over_gc_b.mean);
          }
        }
        const Stats st = stats_of(means);
        return value_of(st.n >= 2 && st.mean > 0 ? st.std / st.mean : kMissing);
      });
}

// A Markdown table cell: a '|' would end it.
std::string markdown(std::string text) {
  for (std::size_t at = text.find('|'); at != std::string::npos; at = text.find('|', at + 2)) {
    text.replace(at, 1, "\\|");
  }
  return text;
}

}  // namespace

std::vector<ReproductionRow> reproduction_rows(const CampaignSummary& s) {
  RowBuilder b(s);
  strength_rows(s, b);
  weibull_rows(s, b);
  microstructure_rows(s, b);
  run_rows(s, b);
  return b.take();
}

std::string reproduction_value_text(const ReproductionValue& v) {
  if (v.status != "value") return v.status;
  std::string t = fmt::format("{:.3g}", v.value);
  if (v.has_interval) t += fmt::format(" [{:.3g}, {:.3g}]", v.low, v.high);
  if (v.has_spread) t += fmt::format(" ± {:.2g}", v.spread);
  return t;
}

std::string reproduction_markdown(const CampaignSummary& s, const std::string& version) {
  int done = 0, failed = 0, missing = 0;
  for (const LoadedRun& r : s.runs) {
    if (r.ok) {
      ++done;
    } else if (r.error == "not run") {
      ++missing;
    } else {
      ++failed;
    }
  }
  std::string m =
      fmt::format("# Reproduction of the paper's observations: campaign {}\n\n", s.spec.name);
  if (!version.empty()) m += version + ". ";
  m += fmt::format(
      "Runs: {} jobs, {} done, {} failed, {} missing (not run). Generated from summary.json "
      "(`reproduction`); the rules: docs/compare.md, *The reproduction table*. Uncertainty: "
      "[low, high] a 95 % bootstrap interval over configurations, ± a standard deviation.\n\n",
      s.runs.size(), done, failed, missing);
  m += "| observation | where | paper | DEM | FEM | verdict DEM | verdict FEM | agrees when |\n";
  m += "|---|---|---|---|---|---|---|---|\n";
  for (const ReproductionRow& r : s.reproduction) {
    m +=
        fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} |\n", markdown(r.observation),
                    markdown(r.where), markdown(r.paper), reproduction_value_text(r.dem),
                    reproduction_value_text(r.fem), r.dem.verdict, r.fem.verdict, markdown(r.rule));
  }
  return m;
}

}  // namespace cellbreak::compare
