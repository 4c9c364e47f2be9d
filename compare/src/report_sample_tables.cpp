// The report's tables of what the runs test per sample: the strength causes
// (strength_causes.hpp) and the headline per sample (sample_headline.hpp).
#include <cmath>

#include <fmt/format.h>

#include "report_html.hpp"

namespace cellbreak::compare::report_html {

std::string strength_causes_table(const CampaignSummary& s) {
  if (s.strength_causes.empty()) return "<p>no runs with a strength</p>\n";
  std::string h =
      "<table class=\"verdicts\"><tr><th>eta</th><th>method</th><th>runs</th>"
      "<th>sigma_c/Cn (held)</th><th>at the first loss of equilibrium (no hold)</th>"
      "<th>runs with an initial-contact limit</th><th>r&sup2; of sigma_c against it</th>"
      "<th>Weibull m of sigma_c</th><th>of sigma_c / F_limit</th><th>of F_limit</th>"
      "<th>of the first-loss sigma_c</th></tr>\n";
  const auto mean_std = [](const Stats& st) {
    return st.n > 1 ? fmt::format("{} &plusmn; {}", number(st.mean, 4), number(st.std, 2))
                    : number(st.mean, 4);
  };
  for (const StrengthCauses& c : s.strength_causes) {
    const bool dem = c.method == "dem";
    h += fmt::format(
        "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>"
        "<td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
        c.eta, dem ? "dem" : (s.spec.fem_rigid ? "fem (rigid grains)" : "fem"), c.runs,
        mean_std(c.sigma_c_over_cn), dem ? mean_std(c.first_loss_sigma_c_over_cn) : "&ndash;",
        c.runs_with_limit, number(c.r_squared, 3), number(c.weibull_m, 3),
        number(c.weibull_m_over_limit, 3), number(c.weibull_m_limit, 3),
        dem ? number(c.weibull_m_first_loss, 3) : "&ndash;");
  }
  return h + "</table>\n";
}

std::string sample_headline_table(const CampaignSummary& s) {
  const SampleHeadline& h = s.sample_headline;
  std::string out = fmt::format(
      "<p>{} of {} samples with both strengths pass ({} samples where both methods ran; a sample "
      "without a strength in either is not judged). The samples that do not pass or are not "
      "judged, with the FEM against the DEM's first loss of equilibrium (both methods' first "
      "mechanism; the FEM's load a lower bound where it has no failure):</p>\n",
      h.passed, h.judged, h.samples);
  out +=
      "<table class=\"verdicts\"><tr><th>sample</th><th>FEM/DEM</th><th>tolerance</th>"
      "<th>DEM Fc/F_limit (own contacts)</th><th>FEM Fc/F_limit</th><th>farther from its "
      "limit load</th><th>FEM / DEM at its first loss</th></tr>\n";
  int listed = 0;
  for (const SampleRatio& p : h.points) {
    if (p.judged && p.passed) continue;
    ++listed;
    const std::string fem_limit =
        p.fem_lower_bound
            ? fmt::format("no failure: its largest load {} of the initial-contact limit",
                          number(p.fem_lower_bound_over_initial_limit, 4))
            : number(p.fem_over_limit, 4);
    out += fmt::format(
        "<tr class=\"fail\"><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>"
        "<td>{}{}</td></tr>\n",
        run_label(p.run), p.judged ? number(p.ratio, 4) : "not judged", number(p.tolerance, 3),
        number(p.dem_over_limit, 4), fem_limit, p.farther.empty() ? "&ndash;" : p.farther,
        p.fem_lower_bound && std::isfinite(p.first_loss_ratio) ? "&ge; " : "",
        number(p.first_loss_ratio, 4));
  }
  if (listed == 0) out += "<tr><td colspan=\"7\">none</td></tr>\n";
  return out + "</table>\n";
}

}  // namespace cellbreak::compare::report_html
