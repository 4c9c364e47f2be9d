// The report's table of the solver-path spread (the campaign file's path_spread).
#include <fmt/format.h>

#include "cellbreak/compare/path_spread.hpp"
#include "report_html.hpp"

namespace cellbreak::compare::report_html {

std::string path_spread_table(const CampaignSummary& s) {
  if (!s.spec.path_spread) return "";
  std::string h =
      "<table class=\"verdicts\"><tr><th>eta</th><th>theta</th><th>method</th><th>variant: "
      "strength / default run's (mean over configurations; largest |ratio &minus; 1|; runs "
      "without a strength or missing)</th><th>spread</th><th>headline tolerance there</th>"
      "</tr>\n";
  for (const PathSpreadPoint& p : s.path_spread) {
    std::string cells;
    for (const PathVariantSpread& v : p.variants) {
      cells += fmt::format("{}{}: {} ({}", cells.empty() ? "" : "<br>", escape(v.name),
                           number(v.ratio.mean, 4), number(v.max_deviation, 3));
      if (v.without_strength > 0)
        cells += fmt::format("; {} without a strength", v.without_strength);
      if (v.missing > 0) cells += fmt::format("; {} missing", v.missing);
      cells += ")";
    }
    const HeadlineTolerance t = headline_tolerance(s, p.eta, p.theta_deg);
    h += fmt::format(
        "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{} ({})</td></tr>\n", p.eta,
        p.theta_deg, p.method == "fem" ? "fem (rigid grains)" : p.method, cells,
        number(p.spread, 3), number(t.tolerance, 3), t.basis);
  }
  return h + "</table>\n";
}

}  // namespace cellbreak::compare::report_html
