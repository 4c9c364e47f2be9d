// The report's figures of a campaign summary, as PlotFigure data (gnuplot_figure.hpp):
// the strength and every per-run quantity against theta, theta_c, Weibull plots and
// moduli, Hiramatsu, the FEM/DEM ratio with its tolerance band, Pc(Theta') insets and
// eq:micro_model against Fc/d. The one list of figures: the report renders it, and its
// names are the figure ids of index.html.
#pragma once

#include <string>
#include <vector>

#include "cellbreak/compare/campaign_summary.hpp"
#include "cellbreak/compare/gnuplot_figure.hpp"

namespace cellbreak::compare {

std::vector<PlotFigure> report_figures(const CampaignSummary& summary);

// The headline figure of a campaign with an E/Cn sweep: FEM/DEM against E/Cn on a log axis,
// one line per (eta, theta) ending on its rigid-grain point (fem_rigid) at 10 x the stiffest
// E/Cn beside the DEM at 1, or on the sweep's fitted limit there.
PlotFigure ratio_limit_figure(const CampaignSummary& summary);

// The names of report_figures(summary), in order.
std::vector<std::string> report_figure_names(const CampaignSummary& summary);

}  // namespace cellbreak::compare
