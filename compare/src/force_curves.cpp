#include "cellbreak/compare/force_curves.hpp"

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
};

Columns columns_of(const std::string& method) {
  if (method == "dem") return {"time", "bottom_force"};
  if (method == "fem") return {"step", "force_top"};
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
                                  int failure_step, double cn, double diameter) {
  const Columns c = columns_of(method);
  auto columns = read_csv_columns(curve_csv, {c.time, c.force, "step"});
  const std::vector<double>& t = columns[c.time];
  const std::vector<double>& force = columns[c.force];
  const std::vector<double>& step = columns["step"];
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
  }
  if (curve.tc_at_failure) curve.failure_force_over_cn_d = force[failure_row] / scale;
  return curve;
}

std::string force_curve_figure_name(const RunKey& sample) {
  std::string name = "force_" + run_label(sample);
  for (char& ch : name) {
    if (ch == '/') ch = '_';
  }
  return name;
}

namespace {

bool same_sample(const RunKey& a, const RunKey& b) {
  return a.eta == b.eta && a.configuration == b.configuration && a.theta_deg == b.theta_deg;
}

PlotFigure sample_figure(const CampaignSummary& s, const RunKey& key, const fs::path& root) {
  PlotFigure f{force_curve_figure_name(key),
               fmt::format("Force against normalised time, {}", run_label(key)),
               "t / t_c (t_c: failure)",
               "F / (Cn d)",
               false,
               {}};
  std::string notes;
  for (const LoadedRun& r : s.runs) {
    if (!r.ok || !r.job.primary || !same_sample(r.job.run, key)) continue;
    if (r.curve_csv.empty()) {
      notes += fmt::format("; {}: no curve.csv", r.job.method);
      continue;
    }
    try {
      const ForceCurve c = normalised_force_curve(root / r.curve_csv, r.job.method, r.failure_step,
                                                  r.analysis.cn, r.diameter);
      const std::string legend =
          c.tc_at_failure ? fmt::format("{} ({})", r.job.method, r.criterion)
                          : fmt::format("{} (no failure: t_c = end of run)", r.job.method);
      f.series.push_back({legend, "lines", c.t_over_tc, c.force_over_cn_d, {}, {}, {}});
      if (c.tc_at_failure) {
        f.series.push_back({fmt::format("{} failure at step {}", r.job.method, r.failure_step),
                            "points",
                            {1.0},
                            {c.failure_force_over_cn_d},
                            {},
                            {},
                            {}});
      }
    } catch (const std::exception& e) {
      notes += fmt::format("; {}: {}", r.job.method, e.what());
    }
  }
  f.title += notes;
  return f;
}

}  // namespace

std::vector<PlotFigure> force_curve_figures(const CampaignSummary& s, const fs::path& root) {
  std::vector<PlotFigure> figures;
  for (const RunKey& key : campaign_runs(s.spec)) {
    bool any = false;
    for (const LoadedRun& r : s.runs) {
      any = any || (r.ok && r.job.primary && same_sample(r.job.run, key));
    }
    if (any) figures.push_back(sample_figure(s, key, root));
  }
  return figures;
}

}  // namespace cellbreak::compare
