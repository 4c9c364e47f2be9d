// The paper's opening picture, per sample: both methods' force curves F / (Cn d) against
// the normalised time t / t_c, overlaid, with Fc and the failure step marked at their true
// heights, and a second panel against the platen displacement / d. Columns are read from
// each run's curve.csv by name (both solvers may add columns): DEM t = `time`, F =
// min(`applied_force`, `bottom_force`), the force the disk carries as Fc is defined (the
// per-step reaction alone includes the impulses of impacts, docs/compare.md); FEM t = `step`
// (the load-step number; its `time` column is a load parameter, not monotonic past the
// peak), F = `force_top`. t_c is the t of the row whose `step` is the result's failure step;
// a run without failure (or whose failure step is not in its curve) uses the last row's t,
// and the legend says so. The y-axis is set by the pre-failure data (1.3 x the larger
// pre-failure maximum): post-failure values beyond it are clipped and marked at the top.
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
  std::vector<double> displacement_over_d;  // platen_displacement / d
  std::vector<int> step;
  std::size_t failure_row = 0;  // rows before it are pre-failure (= size without failure)
  // Row in equilibrium (DEM: |reaction - applied| <= tolerance x applied, as the failure
  // criterion counts it; every FEM row). Fc is the largest carried force of such a row before
  // failure, so the curve draws these and every row after failure; the pre-failure rows out
  // of equilibrium (holds, impacts) are points of their own.
  std::vector<char> in_equilibrium;
  double tc = 0;               // in the method's time unit (s for DEM, steps for FEM)
  bool tc_at_failure = false;  // false: t_c is the last row's t
  double failure_force_over_cn_d = kMissing;  // at the failure row
};

// Throws InputError (curve.csv unreadable) or std::invalid_argument (unknown method).
// equilibrium_tolerance: the DEM run's (result.json solver_settings); negative: every row
// is in equilibrium.
ForceCurve normalised_force_curve(const std::filesystem::path& curve_csv, const std::string& method,
                                  int failure_step, double cn, double diameter,
                                  double equilibrium_tolerance = -1);

// The largest force of a row in equilibrium before the failure row (every row without
// failure), NaN when none.
double pre_failure_max(const ForceCurve& curve);

// The force axis' top for these curves: kForceAxisHeadroom x the larger pre-failure maximum
// (and of the Fc values given); NaN when there is none.
inline constexpr double kForceAxisHeadroom = 1.3;
double force_axis_top(const std::vector<ForceCurve>& curves, const std::vector<double>& fc);

// "force_eta_2_config_0_theta_30"; the displacement panel adds "_displacement".
std::string force_curve_figure_name(const RunKey& sample);

// Two figures per sample with at least one finished primary run, in run order: against
// t / t_c, then against the platen displacement / d. A curve that cannot be read is left out
// and the figure's title says why. The run's limit load (LoadedRun::limit), when known, is a
// horizontal line.
std::vector<PlotFigure> force_curve_figures(const CampaignSummary& summary,
                                            const std::filesystem::path& root);

}  // namespace cellbreak::compare
