#include "cellbreak/compare/summary_json.hpp"

#include <cmath>

#include "cellbreak/compare/campaign_analysis.hpp"
#include "cellbreak/compare/limit_referee.hpp"

namespace cellbreak::compare {

using nlohmann::json;

namespace {

json to_json(const Interval& i) {
  if (!std::isfinite(i.low) || !std::isfinite(i.high)) return nullptr;
  return {{"low", i.low}, {"high", i.high}};
}

json to_json(const WeibullSummary& w) {
  json j{{"n", w.n}, {"least_squares", nullptr}, {"maximum_likelihood", nullptr}};
  if (!w.least_squares || !w.maximum_likelihood) return j;
  const WeibullFit& ls = *w.least_squares;
  const WeibullFit& ml = *w.maximum_likelihood;
  j["least_squares"] = {{"m", number_or_null(ls.m)},
                        {"sigma0_over_cn", number_or_null(ls.sigma0)},
                        {"r_squared", number_or_null(ls.r_squared)},
                        {"m_interval", to_json(w.intervals.least_squares)}};
  j["maximum_likelihood"] = {{"m", number_or_null(ml.m)},
                             {"m_unbiased", number_or_null(ml.m_unbiased)},
                             {"sigma0_over_cn", number_or_null(ml.sigma0)},
                             {"m_unbiased_interval", to_json(w.intervals.maximum_likelihood)}};
  j["bootstrap_configurations"] = w.intervals.configurations;
  j["sorted_strengths"] = w.sorted_strengths;
  j["survival"] = w.survival;
  return j;
}

json to_json(const ThetaPoint& p) {
  json j{{"theta_deg", p.theta_deg},
         {"runs_without_failure", p.runs_without_failure},
         {"runs_unconverged", p.runs_unconverged}};
  for (const PointQuantity& q : point_quantities()) j[q.key] = to_json(p.*q.stats);
  for (const PointDirection& q : point_directions()) j[q.key] = number_or_null(p.*q.mean_deg);
  return j;
}

json to_json(const MethodCurve& m) {
  json curve = json::array();
  for (const ThetaPoint& p : m.curve) curve.push_back(to_json(p));
  return {{"curve", curve},
          {"runs_without_failure", m.runs_without_failure},
          {"runs_unconverged", m.runs_unconverged},
          {"theta_c",
           {{"value", number_or_null(m.theta_c.theta_c)},
            {"low", number_or_null(m.theta_c.low)},
            {"high", number_or_null(m.theta_c.high)},
            {"configurations", m.theta_c.configurations}}},
          {"weibull", to_json(m.weibull)},
          {"hiramatsu_sigma_c_over_cn", to_json(m.hiramatsu_sigma_c_over_cn)}};
}

json to_json(const LoadedRun& r) {
  json j{{"job", r.label},
         {"run", run_label(r.job.run)},
         {"eta", r.job.run.eta},
         {"configuration", r.job.run.configuration},
         {"theta_deg", r.job.run.theta_deg},
         {"method", r.job.method},
         {"primary", r.job.primary},
         {"young_over_cn", r.job.young_over_cn},
         {"ok", r.ok},
         {"pvd", r.pvd}};
  if (!r.job.variant.empty()) j["variant"] = r.job.variant;  // path_spread only
  if (r.ok) {
    j["criterion"] = r.criterion;
    j["stop_reason"] = r.stop_reason;
    j["failure_step"] = r.failure_step;
    j["analysis"] = run_analysis_to_json(r.analysis, false);  // bins: report/angular/
    const RunLimit& l = r.limit;
    j["limit"] = {
        {"status", l.status},
        {"sigma_yy_over_cn", number_or_null(l.sigma_yy_over_cn)},
        {"contacts", l.contacts},
        {"initial_status", l.initial_status},
        {"initial_sigma_yy_over_cn", number_or_null(l.initial_sigma_yy_over_cn)},
        {"initial_contacts", l.initial_contacts},
        {"fc_over_limit", number_or_null(l.fc_over_limit)},
        {"fc_over_initial_limit", number_or_null(l.fc_over_initial_limit)},
        {"lower_bound_over_initial_limit", number_or_null(l.lower_bound_over_initial_limit)},
        {"bonds_broken_before_fc", l.bonds_broken_before_fc}};
    if (r.job.method == "dem")
      j["first_loss_sigma_c_over_cn"] = number_or_null(r.first_loss_sigma_c_over_cn);
  }
  return j;
}

json to_json(const SampleHeadline& h) {
  json points = json::array();
  for (const SampleRatio& p : h.points) {
    points.push_back({{"run", run_label(p.run)},
                      {"judged", p.judged},
                      {"ratio", number_or_null(p.ratio)},
                      {"tolerance", p.tolerance},
                      {"passed", p.passed},
                      {"dem_over_limit", number_or_null(p.dem_over_limit)},
                      {"fem_over_limit", number_or_null(p.fem_over_limit)},
                      {"farther", p.farther},
                      {"first_loss_ratio", number_or_null(p.first_loss_ratio)},
                      {"fem_lower_bound", p.fem_lower_bound},
                      {"fem_lower_bound_over_initial_limit",
                       number_or_null(p.fem_lower_bound_over_initial_limit)}});
  }
  return {{"samples", h.samples}, {"judged", h.judged}, {"passed", h.passed}, {"points", points}};
}

json to_json(const StrengthCauses& c) {
  json j{{"eta", c.eta},
         {"method", c.method},
         {"runs", c.runs},
         {"sigma_c_over_cn", to_json(c.sigma_c_over_cn)},
         {"runs_with_limit", c.runs_with_limit},
         {"r_squared", number_or_null(c.r_squared)},
         {"weibull_m", number_or_null(c.weibull_m)},
         {"weibull_m_over_limit", number_or_null(c.weibull_m_over_limit)},
         {"weibull_m_limit", number_or_null(c.weibull_m_limit)}};
  if (c.method == "dem") {
    j["first_loss_sigma_c_over_cn"] = to_json(c.first_loss_sigma_c_over_cn);
    j["weibull_m_first_loss"] = number_or_null(c.weibull_m_first_loss);
  }
  return j;
}

// A FEM point (of the E/Cn sweep or with rigid grains) against the DEM; the sweep adds its E/Cn.
json to_json(const SweepPoint& p) {
  return {{"eta", p.eta},
          {"theta_deg", p.theta_deg},
          {"sigma_yy_over_cn", to_json(p.sigma_yy_over_cn)},
          {"dem_sigma_yy_over_cn", to_json(p.dem_sigma_yy_over_cn)},
          {"runs_without_failure", p.runs_without_failure},
          {"runs_unconverged", p.runs_unconverged},
          {"missing", p.missing},
          {"ratio", number_or_null(p.ratio)}};
}

json to_json(const LimitRefereePoint& p) {
  json j{{"eta", p.eta}, {"theta_deg", p.theta_deg}, {"farther", p.farther}};
  for (const auto& [method, stats] : p.fc_over_limit) {
    j[method] = {{"fc_over_limit", to_json(stats)},
                 {"fc_over_initial_limit", to_json(p.fc_over_initial_limit.at(method))},
                 {"above", p.above.at(method)},
                 {"above_after_rupture", p.above_after_rupture.at(method)}};
  }
  return j;
}

// Per method: the runs with a failure and a limit load, and those above it (limit_referee.hpp).
json limit_counts_json(const CampaignSummary& s) {
  json j = json::object();
  for (const std::string& method : s.spec.methods) {
    int with_limit = 0, without_limit = 0, above = 0, above_after_rupture = 0, unbounded = 0;
    for (const LoadedRun& r : s.runs) {
      if (r.job.method != method || !refereed(r, s.spec)) continue;
      with_limit += std::isfinite(r.limit.fc_over_limit) ? 1 : 0;
      without_limit += r.analysis.peak_found && !std::isfinite(r.limit.fc_over_limit) ? 1 : 0;
      unbounded += r.limit.status == "unbounded" ? 1 : 0;
    }
    for (const LimitRefereePoint& p : s.limit_referee) {
      if (auto it = p.above.find(method); it != p.above.end()) above += it->second;
      if (auto it = p.above_after_rupture.find(method); it != p.above_after_rupture.end()) {
        above_after_rupture += it->second;
      }
    }
    j[method] = {{"runs_with_limit", with_limit},
                 {"runs_without_limit", without_limit},
                 {"unbounded", unbounded},
                 {"above_limit", above},
                 {"above_limit_after_rupture", above_after_rupture},
                 {"tolerance", limit_excess_tolerance(method)}};
  }
  return j;
}

json to_json(const Observation& o) {
  return {{"observation", o.observation},
          {"method", o.method},
          {"paper", o.paper},
          {"ours", number_or_null(o.ours)},
          {"ours_where", o.ours_where}};
}

json to_json(const RigidLimit& f) {
  return {{"points", f.points},
          {"limit", number_or_null(f.limit)},
          {"slope", number_or_null(f.slope)},
          {"next_pair_limit", number_or_null(f.next_pair_limit)},
          {"uncertainty", number_or_null(f.uncertainty)},
          {"observed_order", number_or_null(f.observed_order)},
          {"stiffest_young_over_cn", number_or_null(f.stiffest_young_over_cn)},
          {"stiffest_ratio", number_or_null(f.stiffest_ratio)}};
}

json to_json(const StrengthRatioLimit& l) {
  return {{"eta", l.eta},
          {"theta_deg", l.theta_deg},
          {"fit", to_json(l.fit)},
          {"basis", l.basis},
          {"judged", number_or_null(l.judged)},
          {"judged_young_over_cn", number_or_null(l.judged_young_over_cn)},
          {"tolerance", number_or_null(l.tolerance)},
          {"tolerance_basis", l.tolerance_basis}};
}

json to_json(const PathSpreadPoint& p) {
  json variants = json::array();
  for (const PathVariantSpread& v : p.variants) {
    variants.push_back({{"name", v.name},
                        {"ratio", to_json(v.ratio)},
                        {"max_deviation", number_or_null(v.max_deviation)},
                        {"missing", v.missing},
                        {"without_strength", v.without_strength}});
  }
  return {{"eta", p.eta},
          {"theta_deg", p.theta_deg},
          {"method", p.method},
          {"spread", number_or_null(p.spread)},
          {"variants", variants}};
}

// What the headline verdict is on: the limit everywhere, or somewhere a finite E/Cn.
json headline_json(const CampaignSummary& s) {
  int limits = 0;
  for (const StrengthRatioLimit& l : s.strength_ratio_limit) limits += l.basis == "limit" ? 1 : 0;
  const int n = static_cast<int>(s.strength_ratio_limit.size());
  return {{"check", "FEM/DEM strength ratio as E/Cn -> inf"},
          {"points", n},
          {"points_with_limit", limits},
          {"basis", n == 0             ? "none"
                    : s.spec.fem_rigid ? "rigid grains"
                    : limits == n      ? "limit"
                                       : "finite E/Cn where no limit"},
          {"tolerance", s.spec.tolerances.strength_ratio},
          {"passed", s.headline_passed}};
}

json to_json(const ReproductionValue& v) {
  json j{{"status", v.status}, {"verdict", v.verdict}};
  if (v.status != "value") return j;
  j["value"] = number_or_null(v.value);
  j["interval"] = v.has_interval ? json{{"low", v.low}, {"high", v.high}} : json(nullptr);
  j["std"] = v.has_spread ? json(v.spread) : json(nullptr);
  return j;
}

json to_json(const ReproductionRow& r) {
  return {
      {"observation", r.observation}, {"where", r.where},     {"paper", r.paper}, {"rule", r.rule},
      {"dem", to_json(r.dem)},        {"fem", to_json(r.fem)}};
}

json runs_json(const CampaignSummary& s, json& failed) {
  json runs = json::array();
  for (const LoadedRun& r : s.runs) {
    if (!r.ok) failed.push_back({{"job", r.label}, {"error", r.error}});
    runs.push_back(to_json(r));
  }
  return runs;
}

json curves_json(const CampaignSummary& s) {
  json per_eta = json::array();
  for (const EtaCurves& e : s.per_eta) {
    json j{{"eta", e.eta}};
    for (const MethodCurve& m : e.methods) j[m.method] = to_json(m);
    per_eta.push_back(j);
  }
  return per_eta;
}

}  // namespace

json number_or_null(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}

json to_json(const Stats& s) {
  return {{"mean", number_or_null(s.mean)}, {"std", number_or_null(s.std)}, {"n", s.n}};
}

json to_json(const Verdict& v) {
  return {
      {"check", v.check},          {"where", v.where},         {"value", number_or_null(v.value)},
      {"target", v.target},        {"tolerance", v.tolerance}, {"passed", v.passed},
      {"in_verdict", v.in_verdict}};
}

json summary_to_json(const CampaignSummary& s) {
  json j;
  j["format"] = kSummaryFormat;
  j["version"] = 1;
  j["campaign"] = campaign_to_json(s.spec);
  const int jobs = static_cast<int>(s.runs.size());
  j["counts"] = {{"jobs", jobs}, {"ok", jobs - s.failed}, {"failed", s.failed}};
  json failed = json::array();
  j["runs"] = runs_json(s, failed);
  j["failed_runs"] = failed;
  j["per_eta"] = curves_json(s);
  json pooled;
  for (const auto& [method, w] : s.pooled_weibull) pooled[method] = to_json(w);
  j["pooled_weibull"] = pooled;
  json sweep = json::array();
  for (const SweepPoint& p : s.fem_sweep) {
    json point = to_json(p);
    point["young_over_cn"] = p.young_over_cn;
    sweep.push_back(point);
  }
  j["fem_sweep"] = sweep;
  if (s.spec.fem_rigid) {
    json rigid = json::array();
    for (const SweepPoint& p : s.fem_rigid) rigid.push_back(to_json(p));
    j["fem_rigid"] = rigid;
  }
  json ratios = json::array(), differences = json::array();
  for (const StrengthRatio& r : s.strength_ratio) {
    ratios.push_back(
        {{"eta", r.eta}, {"theta_deg", r.theta_deg}, {"ratio", number_or_null(r.ratio)}});
  }
  for (const ThetaCDifference& d : s.theta_c_difference) {
    differences.push_back({{"eta", d.eta},
                           {"dem", number_or_null(d.dem)},
                           {"fem", number_or_null(d.fem)},
                           {"difference", number_or_null(d.difference)}});
  }
  j["strength_ratio"] = ratios;
  j["theta_c_difference"] = differences;
  json limits = json::array();
  for (const StrengthRatioLimit& l : s.strength_ratio_limit) limits.push_back(to_json(l));
  j["strength_ratio_limit"] = limits;
  j["headline"] = headline_json(s);
  if (s.spec.path_spread) {
    j["path_spread"] = json::array();
    for (const PathSpreadPoint& p : s.path_spread) j["path_spread"].push_back(to_json(p));
  }
  if (s.spec.fem_rigid) j["sample_headline"] = to_json(s.sample_headline);
  j["strength_causes"] = json::array();
  for (const StrengthCauses& c : s.strength_causes) j["strength_causes"].push_back(to_json(c));
  j["limit_referee"] = json::array();
  for (const LimitRefereePoint& p : s.limit_referee) j["limit_referee"].push_back(to_json(p));
  j["counts"]["limit"] = limit_counts_json(s);
  j["verdicts"] = json::array();
  for (const Verdict& v : s.verdicts) j["verdicts"].push_back(to_json(v));
  j["all_passed"] = s.all_passed;
  j["verdict_passed"] = s.verdict_passed;
  j["observations"] = json::array();
  for (const Observation& o : s.observations) j["observations"].push_back(to_json(o));
  j["reproduction"] = json::array();
  for (const ReproductionRow& r : s.reproduction) j["reproduction"].push_back(to_json(r));
  return j;
}

}  // namespace cellbreak::compare
