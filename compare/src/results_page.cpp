#include "cellbreak/compare/results_page.hpp"

#include <fmt/format.h>

#include "cellbreak/compare/campaign_file.hpp"
#include "cellbreak/compare/gnuplot_figure.hpp"
#include "cellbreak/compare/report_figures.hpp"
#include "cellbreak/compare/reproduction_table.hpp"
#include "cellbreak/compare/run_table_csv.hpp"
#include "cellbreak/compare/summary_json.hpp"
#include "cellbreak/meshes/atomic_file.hpp"
#include "cellbreak/meshes/error.hpp"
#include "cellbreak/meshes/json_file.hpp"
#include "report_html.hpp"

namespace cellbreak::compare {

namespace fs = std::filesystem;
namespace html = report_html;

namespace {

// `--preset NAME` when the spec is that preset, else the campaign.json beside the page.
std::string campaign_argument(const CampaignSpec& spec) {
  try {
    if (campaign_to_json(campaign_preset(spec.name)) == campaign_to_json(spec))
      return "--preset " + spec.name;
  } catch (const InputError&) {
    // no preset of that name
  }
  return "campaign.json";
}

std::string command_text(const std::string& campaign, const std::string& output,
                         const std::string& label) {
  return fmt::format("cellbreak campaign {} -o {} --job {}", campaign, output, label);
}

// The sum of the jobs' own wall times (done.json), in seconds; the count of jobs that had one.
double job_seconds(const CampaignSummary& s, const fs::path& root, int& counted) {
  double total = 0.0;
  counted = 0;
  for (const LoadedRun& r : s.runs) {
    const fs::path done = job_directory(root, r.job) / kDoneMarker;
    if (!fs::is_regular_file(done)) continue;
    try {
      const nlohmann::json j = meshes::read_json_file(done);
      if (j.contains("wall_seconds") && j["wall_seconds"].is_number()) {
        total += j["wall_seconds"].get<double>();
        ++counted;
      }
    } catch (const InputError&) {
      // A damaged marker: the job is reported as the analysis found it; no time from it.
    }
  }
  return total;
}

std::string figure_html(const PlotFigure& f) {
  return fmt::format(
      "<figure id=\"fig-{0}\"><img src=\"{0}.svg\" alt=\"{1}\" width=\"600\">"
      "<figcaption>{1} &mdash; data: <a href=\"{0}.csv\">{0}.csv</a></figcaption></figure>\n",
      f.name, html::escape(f.title));
}

std::string run_table(const CampaignSummary& s) {
  std::string h =
      "<table><tr><th>job</th><th>failure (stop)</th><th>sigma_yy/Cn</th><th>sigma_c/Cn</th>"
      "<th>regenerate it</th></tr>\n";
  const std::string campaign = campaign_argument(s.spec);  // once: it compares two specs
  for (const LoadedRun& r : s.runs) {
    const std::string command = html::escape(command_text(campaign, s.spec.name, r.label));
    if (!r.ok) {
      h += fmt::format(
          "<tr class=\"fail\"><td>{}</td><td colspan=\"3\">not analysed: {}</td>"
          "<td><code>{}</code></td></tr>\n",
          html::escape(r.label), html::escape(r.error), command);
      continue;
    }
    h += fmt::format(
        "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td><code>{}</code></td></tr>\n",
        html::escape(r.label), html::escape(r.criterion + " (" + r.stop_reason + ")"),
        html::number(r.analysis.sigma_yy_over_cn, 4), html::number(r.analysis.sigma_c_over_cn, 4),
        command);
  }
  return h + "</table>\n";
}

}  // namespace

std::string regenerate_command(const CampaignSpec& spec, const std::string& label,
                               const std::string& output) {
  return command_text(campaign_argument(spec), output, label);
}

void write_results_page(const CampaignSummary& s, const fs::path& root, const fs::path& out,
                        const std::string& version) {
  fs::create_directories(out);
  const nlohmann::json summary = summary_to_json(s);
  write_file_atomically(out / "summary.json", page_summary(summary).dump(1) + "\n");
  write_file_atomically(out / kRunsTableFile, runs_csv(summary));
  write_file_atomically(out / "reproduction.md", reproduction_markdown(s, version));
  write_file_atomically(out / "campaign.json", campaign_to_json(s.spec).dump(2) + "\n");
  std::string figures;
  for (const PlotFigure& f : report_figures(s)) {
    render_figure(f, out);
    figures += figure_html(f);
  }
  int timed = 0;
  const double seconds = job_seconds(s, root, timed);

  std::string h = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n";
  h += "<title>cellbreak results: " + html::escape(s.spec.name) + "</title>\n";
  h += std::string(html::kStyle) + "</head><body>\n";
  h += "<h1>cellbreak: DEM and FEM on identical samples &mdash; campaign " +
       html::escape(s.spec.name) + "</h1>\n";
  h += fmt::format(
      "<p>{}. The jobs' own wall times (each job's done.json) add up to {} h over {} jobs "
      "(several run at once with <code>-j</code>). Per-run files (VTK, force curves) are not "
      "kept here: the command beside each run regenerates it into <code>{}/</code>, and "
      "<code>cellbreak report {}</code> then renders the full report of what is there.</p>\n",
      html::escape(version.empty() ? std::string("cellbreak") : version),
      html::number(seconds / 3600.0, 3), timed, html::escape(s.spec.name),
      html::escape(s.spec.name));
  h += html::banner(s);
  h += "<h2 id=\"verdicts\">Verdicts (cross-method tolerances of the campaign file)</h2>\n";
  h += html::verdict_table(s);
  h += "<h2 id=\"rigid-limit\">Headline: FEM/DEM strength ratio as E/Cn &rarr; &infin;</h2>\n";
  h += html::ratio_limit_table(s);
  if (!s.spec.fem_young_over_cn.empty()) {
    h += "<h2 id=\"sweep\">FEM strength sigma_yy/Cn against E/Cn</h2>\n";
    h += html::sweep_table(s);
  }
  h += "<h2 id=\"reproduction\">The paper reproduced (also <a href=\"reproduction.md\">"
       "reproduction.md</a>)</h2>\n";
  h += html::reproduction_table(s);
  h += "<h2 id=\"figures\">Figures</h2>\n" + figures;
  h += "<h2 id=\"runs\">Runs</h2>\n";
  h += run_table(s);
  h += "</body></html>\n";
  write_file_atomically(out / "index.html", h);
}

}  // namespace cellbreak::compare
