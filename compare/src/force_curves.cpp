#include "cellbreak/compare/force_curves.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "cellbreak/meshes/error.hpp"

namespace cellbreak::compare {

namespace fs = std::filesystem;

namespace {

std::vector<std::string> split_line(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  std::string field;
  while (std::getline(in, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

struct Columns {
  const char* time;
  const char* force;
  const char* cap;  // the DEM's applied force: the carried force is min(force, cap)
};

Columns columns_of(const std::string& method) {
  if (method == "dem") return {"time", "bottom_force", "applied_force"};
  if (method == "fem") return {"step", "force_top", nullptr};
  throw std::invalid_argument("force curve: unknown method '" + method + "'");
}

}  // namespace

std::map<std::string, std::vector<double>> read_csv_columns(const fs::path& path,
                                                            const std::vector<std::string>& names) {
  std::ifstream in(path);
  std::string line;
  if (!in || !std::getline(in, line)) {
    throw InputError(path.string() + ": cannot read the header line");
  }
  const std::vector<std::string> header = split_line(line);
  std::map<std::string, std::size_t> index;
  for (const std::string& name : names) {
    std::size_t k = 0;
    while (k < header.size() && header[k] != name) ++k;
    if (k == header.size()) throw InputError(path.string() + ": column '" + name + "' missing");
    index[name] = k;
  }
  std::map<std::string, std::vector<double>> columns;
  for (int row = 2; std::getline(in, line); ++row) {
    if (line.empty()) continue;
    const std::vector<std::string> fields = split_line(line);
    for (const auto& [name, k] : index) {
      const std::string text = k < fields.size() ? fields[k] : std::string();
      char* end = nullptr;
      const double v = std::strtod(text.c_str(), &end);
      if (text.empty() || *end != '\0' || !std::isfinite(v)) {
        throw InputError(fmt::format("{}: line {}: {}: '{}' is not a finite number", path.string(),
                                     row, name, text));
      }
      columns[name].push_back(v);
    }
  }
  return columns;
}

ForceCurve normalised_force_curve(const fs::path& curve_csv, const std::string& method,
                                  int failure_step, double cn, double diameter,
                                  double equilibrium_tolerance) {
  const Columns c = columns_of(method);
  std::vector<std::string> names{c.time, c.force, "step", "platen_displacement"};
  if (c.cap != nullptr) names.emplace_back(c.cap);
  auto columns = read_csv_columns(curve_csv, names);
  const std::vector<double>& t = columns[c.time];
  std::vector<double> force = columns[c.force];
  std::vector<char> equilibrium(force.size(), 1);
  if (c.cap != nullptr) {
    for (std::size_t k = 0; k < force.size(); ++k) {
      const double applied = columns[c.cap][k];
      if (equilibrium_tolerance >= 0) {
        equilibrium[k] = std::abs(force[k] - applied) <= equilibrium_tolerance * applied;
      }
      force[k] = std::min(force[k], applied);
    }
  }
  const std::vector<double>& step = columns["step"];
  const std::vector<double>& displacement = columns["platen_displacement"];
  if (t.empty()) throw InputError(curve_csv.string() + ": no data row");
  ForceCurve curve;
  curve.method = method;
  std::size_t failure_row = t.size();
  for (std::size_t k = 0; k < t.size() && failure_step >= 0; ++k) {
    if (step[k] == failure_step) failure_row = k;
  }
  curve.tc_at_failure = failure_row < t.size() && t[failure_row] > 0;
  curve.tc = curve.tc_at_failure ? t[failure_row] : t.back();
  const double scale = cn * diameter;
  for (std::size_t k = 0; k < t.size(); ++k) {
    curve.t_over_tc.push_back(t[k] / curve.tc);
    curve.force_over_cn_d.push_back(force[k] / scale);
    curve.displacement_over_d.push_back(displacement[k] / diameter);
    curve.step.push_back(static_cast<int>(step[k]));
  }
  curve.failure_row = failure_row;
  curve.in_equilibrium = equilibrium;
  if (curve.tc_at_failure) curve.failure_force_over_cn_d = force[failure_row] / scale;
  return curve;
}

double pre_failure_max(const ForceCurve& c) {
  double largest = kMissing;
  const std::size_t end = std::min(c.failure_row, c.force_over_cn_d.size());
  for (std::size_t k = 0; k < end; ++k) {
    if (k < c.in_equilibrium.size() && c.in_equilibrium[k] == 0) continue;
    if (!(largest >= c.force_over_cn_d[k])) largest = c.force_over_cn_d[k];
  }
  return largest;
}

double force_axis_top(const std::vector<ForceCurve>& curves, const std::vector<double>& fc) {
  double largest = 0;
  for (const ForceCurve& c : curves) {
    const double m = pre_failure_max(c);
    if (std::isfinite(m)) largest = std::max(largest, m);
  }
  for (double v : fc) {
    if (std::isfinite(v)) largest = std::max(largest, v);
  }
  return largest > 0 ? kForceAxisHeadroom * largest : kMissing;
}

std::string force_curve_figure_name(const RunKey& sample) {
  std::string name = "force_" + run_label(sample);
  for (char& ch : name) {
    if (ch == '/') ch = '_';
  }
  return name;
}

namespace {

struct LoadedCurve {
  const LoadedRun* run;
  ForceCurve curve;
};

double row_value(const ForceCurve& c, const std::vector<double>& v, int step) {
  for (std::size_t k = 0; k < c.step.size(); ++k) {
    if (c.step[k] == step) return v[k];
  }
  return kMissing;
}

// One panel: x = t / t_c or displacement / d.
PlotFigure panel(const RunKey& key, const std::vector<LoadedCurve>& curves, bool displacement,
                 double top, const std::string& notes) {
  PlotFigure f{force_curve_figure_name(key) + (displacement ? "_displacement" : ""),
               fmt::format("Force {}, {}",
                           displacement ? "against platen displacement" : "against normalised time",
                           run_label(key)),
               displacement ? "platen displacement / d" : "t / t_c (t_c: failure)",
               "F / (Cn d) (DEM: min(applied, reaction))",
               false,
               {}};
  f.title += notes;
  f.key = "below maxcols 2";  // the plot keeps the width; the legend is long
  f.y_min = 0;
  f.y_max = top;
  double x_lo = 1e300, x_hi = -1e300;
  PlotSeries clipped{"beyond the axis (clipped)", "points", {}, {}, {}, {}, {}};
  for (const LoadedCurve& lc : curves) {
    const ForceCurve& c = lc.curve;
    const LoadedRun& r = *lc.run;
    const std::vector<double>& x = displacement ? c.displacement_over_d : c.t_over_tc;
    for (double v : x) x_lo = std::min(x_lo, v), x_hi = std::max(x_hi, v);
    const std::string legend = c.tc_at_failure
                                   ? fmt::format("{} ({})", r.job.method, r.criterion)
                                   : fmt::format("{} (no failure: t_c = end of run)", r.job.method);
    PlotSeries line{legend, "lines", {}, {}, {}, {}, {}};
    PlotSeries off{r.job.method + " out of equilibrium before failure",
                   "points pt 7 ps 0.25",
                   {},
                   {},
                   {},
                   {},
                   {}};
    for (std::size_t k = 0; k < x.size(); ++k) {
      const bool drawn = k >= c.failure_row || k >= c.in_equilibrium.size() || c.in_equilibrium[k];
      PlotSeries& to = drawn ? line : off;
      to.x.push_back(x[k]);
      to.y.push_back(c.force_over_cn_d[k]);
    }
    f.series.push_back(line);
    if (!off.x.empty()) f.series.push_back(off);
    for (std::size_t k = 0; k < x.size(); ++k) {
      if (std::isfinite(top) && c.force_over_cn_d[k] > top) {
        clipped.x.push_back(x[k]);
        clipped.y.push_back(top);
      }
    }
    const double fc = r.analysis.sigma_yy_over_cn;
    const double fc_x = row_value(c, x, r.fc_step);
    if (std::isfinite(fc) && std::isfinite(fc_x)) {
      f.series.push_back({fmt::format("{} Fc = {:.4g} at step {}", r.job.method, fc, r.fc_step),
                          "points",
                          {fc_x},
                          {fc},
                          {},
                          {},
                          {}});
    }
    if (c.tc_at_failure) {
      f.series.push_back({fmt::format("{} failure at step {}", r.job.method, r.failure_step),
                          "points",
                          {x[c.failure_row]},
                          {c.failure_force_over_cn_d},
                          {},
                          {},
                          {}});
    }
  }
  if (!clipped.x.empty()) f.series.push_back(clipped);
  for (const LoadedCurve& lc : curves) {
    const double limit = lc.run->limit.sigma_yy_over_cn;
    if (!std::isfinite(limit) || !(x_lo < x_hi)) continue;
    const bool above = std::isfinite(top) && limit > top;
    f.series.push_back({fmt::format("{} limit load {:.4g}{}", lc.run->job.method, limit,
                                    above ? " (above the axis)" : ""),
                        "lines",
                        {x_lo, x_hi},
                        {limit, limit},
                        {},
                        {},
                        {}});
  }
  return f;
}

std::vector<PlotFigure> sample_figures(const CampaignSummary& s, const RunKey& key,
                                       const fs::path& root) {
  std::string notes;
  std::vector<LoadedCurve> curves;
  std::vector<ForceCurve> plain;
  std::vector<double> fc;
  for (const LoadedRun& r : s.runs) {
    if (!r.ok || !r.job.primary || !same_sample(r.job.run, key)) continue;
    if (r.curve_csv.empty()) {
      notes += fmt::format("; {}: no curve.csv", r.job.method);
      continue;
    }
    try {
      curves.push_back(
          {&r, normalised_force_curve(root / r.curve_csv, r.job.method, r.failure_step,
                                      r.analysis.cn, r.diameter, r.equilibrium_tolerance)});
      plain.push_back(curves.back().curve);
      fc.push_back(r.analysis.sigma_yy_over_cn);
    } catch (const std::exception& e) {
      notes += fmt::format("; {}: {}", r.job.method, e.what());
    }
  }
  const double top = force_axis_top(plain, fc);
  return {panel(key, curves, false, top, notes), panel(key, curves, true, top, notes)};
}

}  // namespace

std::vector<PlotFigure> force_curve_figures(const CampaignSummary& s, const fs::path& root) {
  std::vector<PlotFigure> figures;
  for (const RunKey& key : campaign_runs(s.spec)) {
    bool any = false;
    for (const LoadedRun& r : s.runs) {
      any = any || (r.ok && r.job.primary && same_sample(r.job.run, key));
    }
    if (!any) continue;
    for (PlotFigure& f : sample_figures(s, key, root)) figures.push_back(std::move(f));
  }
  return figures;
}

}  // namespace cellbreak::compare
