// The paper's opening picture, per sample: both methods' force curves F / (Cn d) against
// the normalised time t / t_c, overlaid, with the failure step marked. Columns are read
// from each run's curve.csv by name (both solvers may add columns): DEM t = `time`,
// F = `bottom_force` (the reaction); FEM t = `step` (the load-step number; its `time`
// column is a load parameter, not monotonic past the peak), F = `force_top`. t_c is the t
// of the row whose `step` is the result's failure step; a run without failure (or whose
// failure step is not in its curve) uses the last row's t, and the legend says so.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "cellbreak/compare/campaign_summary.hpp"
#include "cellbreak/compare/gnuplot_figure.hpp"

namespace cellbreak::compare {

// The named columns of a CSV file with a header line. Throws InputError naming the file,
// the column and the line when a column is missing or a value is not a finite number.
std::map<std::string, std::vector<double>> read_csv_columns(const std::filesystem::path& path,
                                                            const std::vector<std::string>& names);

struct ForceCurve {
  std::string method;
  std::vector<double> t_over_tc;
  std::vector<double> force_over_cn_d;
  double tc = 0;               // in the method's time unit (s for DEM, steps for FEM)
  bool tc_at_failure = false;  // false: t_c is the last row's t
  double failure_force_over_cn_d = kMissing;  // at the failure row
};

// Throws InputError (curve.csv unreadable) or std::invalid_argument (unknown method).
ForceCurve normalised_force_curve(const std::filesystem::path& curve_csv, const std::string& method,
                                  int failure_step, double cn, double diameter);

// "force_eta_2_config_0_theta_30"
std::string force_curve_figure_name(const RunKey& sample);

// One figure per sample with at least one finished primary run, in run order. A curve
// that cannot be read is left out and the figure's title says why.
std::vector<PlotFigure> force_curve_figures(const CampaignSummary& summary,
                                            const std::filesystem::path& root);

}  // namespace cellbreak::compare
