#include "cellbreak/compare/report_writer.hpp"

#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>

#include <fmt/format.h>

#include "cellbreak/compare/campaign_layout.hpp"
#include "cellbreak/compare/crack_pattern_svg.hpp"
#include "cellbreak/compare/gnuplot_figure.hpp"
#include "cellbreak/meshes/atomic_file.hpp"
#include "cellbreak/meshes/result_io.hpp"
#include "cellbreak/meshes/sample_io.hpp"

namespace cellbreak::compare {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double num(const json& j) {
  return j.is_number() ? j.get<double>() : kNaN;
}
double num(const json& j, const char* key) {
  return j.is_object() && j.contains(key) ? num(j[key]) : kNaN;
}

std::string html_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '&':
        o += "&amp;";
        break;
      case '"':
        o += "&quot;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

std::string fmt_num(const json& j, int digits = 3) {
  if (!j.is_number()) return "&ndash;";
  if (j.is_number_integer()) return std::to_string(j.get<long long>());
  return fmt::format("{:.{}g}", j.get<double>(), digits);
}

// Curves of one quantity against theta: one series per (method, eta).
PlotFigure curves_figure(const CampaignSpec& spec, const json& summary, const std::string& name,
                         const std::string& key, const std::string& title,
                         const std::string& ylabel) {
  PlotFigure f{name, title, "loading angle theta (deg)", ylabel, false, {}};
  for (const auto& e : summary["per_eta"]) {
    for (const auto& method : spec.methods) {
      PlotSeries s;
      s.title = fmt::format("{} eta {}", method, num(e["eta"]));
      const bool direction = key.rfind("theta_", 0) == 0;
      s.style = direction ? "linespoints" : "yerrorlines";
      for (const auto& p : e[method]["curve"]) {
        s.x.push_back(num(p["theta_deg"]));
        if (direction) {
          s.y.push_back(p.contains(key) ? num(p[key]) : kNaN);
        } else {
          s.y.push_back(p.contains(key) ? num(p[key], "mean") : kNaN);
          s.err.push_back(p.contains(key) ? num(p[key], "std") : kNaN);
        }
      }
      f.series.push_back(s);
    }
  }
  return f;
}

std::vector<PlotFigure> all_figures(const CampaignSpec& spec, const json& summary) {
  std::vector<PlotFigure> figs;
  figs.push_back(curves_figure(spec, summary, "strength_vs_theta", "sigma_yy_over_cn",
                               "Strength against loading angle (mean +- std over configurations)",
                               "sigma_yy / Cn"));
  {
    PlotFigure f{"theta_c_vs_eta",
                 "Critical angle theta_c (bootstrap 95 % interval)",
                 "eta",
                 "theta_c (deg)",
                 false,
                 {}};
    for (const auto& method : spec.methods) {
      PlotSeries s{method, "yrange", {}, {}, {}, {}, {}};
      for (const auto& e : summary["per_eta"]) {
        const auto& tc = e[method]["theta_c"];
        s.x.push_back(num(e["eta"]));
        s.y.push_back(num(tc, "value"));
        s.low.push_back(num(tc, "low"));
        s.high.push_back(num(tc, "high"));
      }
      f.series.push_back(s);
    }
    figs.push_back(f);
  }
  for (const auto& method : spec.methods) {
    PlotFigure f{"weibull_" + method,
                 "Weibull plot, " + method + " (lines: least-squares fits)",
                 "sigma_yy / Cn",
                 "ln(-ln Ps)",
                 true,
                 {}};
    const auto add = [&](const json& w, const std::string& label) {
      if (!w.contains("sorted_strengths")) return;
      PlotSeries pts{label, "points", {}, {}, {}, {}, {}};
      const auto& s = w["sorted_strengths"];
      const auto& ps = w["survival"];
      for (std::size_t i = 0; i < s.size(); ++i) {
        pts.x.push_back(num(s[i]));
        pts.y.push_back(std::log(-std::log(num(ps[i]))));
      }
      f.series.push_back(pts);
      const auto& ls = w["least_squares"];
      if (ls.is_object()) {
        PlotSeries line{label + " fit", "lines", {}, {}, {}, {}, {}};
        const double m = num(ls, "m"), s0 = num(ls, "sigma0_over_cn");
        for (double x : {num(s.front()), num(s.back())}) {
          line.x.push_back(x);
          line.y.push_back(m * std::log(x / s0));
        }
        f.series.push_back(line);
      }
    };
    for (const auto& e : summary["per_eta"]) {
      add(e[method]["weibull"], fmt::format("eta {}", num(e["eta"])));
    }
    add(summary["pooled_weibull"][method], "pooled");
    figs.push_back(f);
  }
  {
    PlotFigure f{"weibull_m_vs_eta", "Weibull modulus against eta", "eta", "m", false, {}};
    for (const auto& method : spec.methods) {
      PlotSeries ls{method + " least squares", "linespoints", {}, {}, {}, {}, {}};
      PlotSeries ml{method + " MLE (unbiased)", "linespoints", {}, {}, {}, {}, {}};
      for (const auto& e : summary["per_eta"]) {
        const auto& w = e[method]["weibull"];
        ls.x.push_back(num(e["eta"]));
        ls.y.push_back(w["least_squares"].is_object() ? num(w["least_squares"], "m") : kNaN);
        ml.x.push_back(num(e["eta"]));
        ml.y.push_back(w["maximum_likelihood"].is_object()
                           ? num(w["maximum_likelihood"], "m_unbiased")
                           : kNaN);
      }
      f.series.push_back(ls);
      f.series.push_back(ml);
    }
    figs.push_back(f);
  }
  {
    PlotFigure f{"hiramatsu_vs_eta",
                 "Hiramatsu estimate sigma_c = 2F/(pi d) over all theta",
                 "eta",
                 "sigma_c / Cn",
                 false,
                 {}};
    for (const auto& method : spec.methods) {
      PlotSeries s{method, "yerrorlines", {}, {}, {}, {}, {}};
      for (const auto& e : summary["per_eta"]) {
        s.x.push_back(num(e["eta"]));
        s.y.push_back(num(e[method]["hiramatsu_sigma_c_over_cn"], "mean"));
        s.err.push_back(num(e[method]["hiramatsu_sigma_c_over_cn"], "std"));
      }
      f.series.push_back(s);
    }
    PlotSeries one{
        "paper (eta 1): 1", "lines", {spec.eta.front(), spec.eta.back()}, {1, 1}, {}, {}, {}};
    f.series.push_back(one);
    figs.push_back(f);
  }
  {
    PlotFigure f{"strength_ratio",
                 "FEM/DEM strength ratio (band: tolerance)",
                 "loading angle theta (deg)",
                 "sigma_yy(FEM) / sigma_yy(DEM)",
                 false,
                 {}};
    for (double eta : spec.eta) {
      PlotSeries s{fmt::format("eta {}", eta), "linespoints", {}, {}, {}, {}, {}};
      for (const auto& r : summary["strength_ratio"]) {
        if (num(r["eta"]) != eta) continue;
        s.x.push_back(num(r["theta_deg"]));
        s.y.push_back(num(r["ratio"]));
      }
      f.series.push_back(s);
    }
    const double t = spec.tolerances.strength_ratio;
    const double x0 = spec.theta_deg.front(), x1 = spec.theta_deg.back();
    f.series.push_back({"1 + tolerance", "lines", {x0, x1}, {1 + t, 1 + t}, {}, {}, {}});
    f.series.push_back({"1 - tolerance", "lines", {x0, x1}, {1 - t, 1 - t}, {}, {}, {}});
    figs.push_back(f);
  }
  const std::vector<std::array<std::string, 3>> per_theta{
      {"a_c", "a_c", "a'_c (branch orientations)"},
      {"a_l", "a_l", "a'_l (branch lengths)"},
      {"a_fn", "a_fn", "a'_fn (radial forces)"},
      {"a_ft", "a_ft", "a'_ft (ortho-radial forces)"},
      {"direction_c", "theta_c_deg", "Theta'_c (deg); paper: 90 - theta"},
      {"direction_l", "theta_l_deg", "Theta'_l (deg); paper: 90 - theta"},
      {"direction_fn", "theta_fn_deg", "Theta'_fn (deg)"},
      {"direction_ft", "theta_ft_deg", "Theta'_ft (deg)"},
      {"anisotropy_term", "anisotropy_term", "anisotropy term A of eq:micro_model"},
      {"z_star", "z_star", "Z* at the peak"},
      {"energy", "fragmentation_energy_over_gc_b", "fragmentation energy / (2 gamma B)"}};
  for (const auto& [name, key, label] : per_theta) {
    figs.push_back(
        curves_figure(spec, summary, name + "_vs_theta", key, label + " against theta", label));
  }
  {
    // The paper's insets: Pc(Theta') at the first and last angle, configuration 0.
    PlotFigure f{"p_c_distribution",
                 "Pc(Theta') of the cohesive branches, configuration 0",
                 "Theta' (deg)",
                 "Pc (1/rad, full-circle normalisation)",
                 false,
                 {}};
    const std::string method = spec.methods.front();
    for (const auto& r : summary["runs"]) {
      if (!r["ok"].get<bool>() || r["method"] != method || r["configuration"] != 0 ||
          !r["primary"].get<bool>()) {
        continue;
      }
      const double theta = num(r["theta_deg"]);
      if (theta != spec.theta_deg.front() && theta != spec.theta_deg.back()) continue;
      const auto& d = r["analysis"]["distribution"];
      PlotSeries s{fmt::format("{} eta {} theta {}", method, num(r["eta"]), theta),
                   "linespoints",
                   {},
                   {},
                   {},
                   {},
                   {}};
      for (std::size_t k = 0; k < d["theta_deg"].size(); ++k) {
        s.x.push_back(num(d["theta_deg"][k]));
        s.y.push_back(num(d["p_c"][k]));
      }
      f.series.push_back(s);
    }
    figs.push_back(f);
  }
  {
    PlotFigure f{"sigma_th_vs_sigma_yy",
                 "eq:micro_model and exact granular stress against Fc/d",
                 "sigma_yy / Cn",
                 "stress / Cn",
                 false,
                 {}};
    double lo = 1e300, hi = -1e300;
    for (const auto& method : spec.methods) {
      PlotSeries th{method + " sigma^th_yy", "points", {}, {}, {}, {}, {}};
      PlotSeries ex{method + " (1/V) sum f l", "points", {}, {}, {}, {}, {}};
      for (const auto& r : summary["runs"]) {
        if (!r["ok"].get<bool>() || r["method"] != method || !r["primary"].get<bool>()) continue;
        const auto& a = r["analysis"];
        const double x = num(a, "sigma_yy_over_cn");
        th.x.push_back(x);
        th.y.push_back(num(a, "sigma_th_yy_over_cn"));
        ex.x.push_back(x);
        ex.y.push_back(num(a, "sigma_exact_yy_over_cn"));
        if (std::isfinite(x)) lo = std::min(lo, x), hi = std::max(hi, x);
      }
      f.series.push_back(th);
      f.series.push_back(ex);
    }
    if (lo < hi) f.series.push_back({"y = x", "lines", {lo, hi}, {lo, hi}, {}, {}, {}});
    figs.push_back(f);
  }
  return figs;
}

std::string verdict_table(const json& summary) {
  std::string h =
      "<table class=\"verdicts\"><tr><th>check</th><th>where</th><th>value</th>"
      "<th>target</th><th>tolerance</th><th>verdict</th></tr>\n";
  for (const auto& v : summary["verdicts"]) {
    const bool ok = v["passed"].get<bool>();
    h += fmt::format(
        "<tr "
        "class=\"{}\"><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
        ok ? "pass" : "fail", html_escape(v["check"].get<std::string>()),
        html_escape(v["where"].get<std::string>()), fmt_num(v["value"]), fmt_num(v["target"]),
        fmt_num(v["tolerance"]), ok ? "pass" : "FAIL");
  }
  return h + "</table>\n";
}

std::string observations_table(const json& summary) {
  std::string h =
      "<table><tr><th>observation</th><th>method</th><th>paper</th><th>ours</th>"
      "<th>over</th></tr>\n";
  for (const auto& o : summary["observations"]) {
    h += fmt::format("<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
                     html_escape(o["observation"].get<std::string>()),
                     html_escape(o["method"].get<std::string>()),
                     html_escape(o["paper"].get<std::string>()), fmt_num(o["ours"]),
                     html_escape(o["ours_where"].get<std::string>()));
  }
  return h + "</table>\n";
}

std::string ratio_map(const CampaignSpec& spec, const json& summary) {
  if (spec.methods.size() < 2) return "<p>one method only</p>\n";
  std::string h = "<table class=\"ratio\"><tr><th>eta \\ theta</th>";
  for (double t : spec.theta_deg) h += fmt::format("<th>{}</th>", t);
  h += "</tr>\n";
  for (double eta : spec.eta) {
    h += fmt::format("<tr><th>{}</th>", eta);
    for (double t : spec.theta_deg) {
      double ratio = kNaN;
      for (const auto& r : summary["strength_ratio"]) {
        if (num(r["eta"]) == eta && num(r["theta_deg"]) == t) ratio = num(r["ratio"]);
      }
      const bool ok = std::isfinite(ratio) && std::abs(ratio - 1) <= spec.tolerances.strength_ratio;
      h += fmt::format("<td class=\"{}\">{}</td>", ok ? "in" : "out",
                       std::isfinite(ratio) ? fmt::format("{:.3f}", ratio) : "&ndash;");
    }
    h += "</tr>\n";
  }
  return h + "</table>\n";
}

void write_angular_csvs(const json& summary, const fs::path& dir) {
  fs::create_directories(dir);
  for (const auto& r : summary["runs"]) {
    if (!r["ok"].get<bool>()) continue;
    std::string name = r["job"].get<std::string>();
    for (char& c : name) {
      if (c == '/') c = '_';
    }
    const auto& d = r["analysis"]["distribution"];
    write_file_atomically(dir / (name + ".csv"), [&](std::ostream& out) {
      out << "theta_deg,count,p_c,mean_length,mean_f_n,mean_f_t\n";
      for (std::size_t k = 0; k < d["theta_deg"].size(); ++k) {
        out << fmt::format("{},{},{},{},{},{}\n", num(d["theta_deg"][k]), num(d["count"][k]),
                           num(d["p_c"][k]), num(d["mean_length"][k]), num(d["mean_f_n"][k]),
                           num(d["mean_f_t"][k]));
      }
    });
  }
}

std::string sweep_table(const CampaignSpec& spec, const json& summary) {
  std::string h = "<table><tr><th>eta</th><th>theta</th>";
  for (double v : spec.fem_young_over_cn) h += fmt::format("<th>E/Cn = {}</th>", v);
  h += "</tr>\n";
  for (double eta : spec.eta) {
    for (double t : spec.theta_deg) {
      h += fmt::format("<tr><td>{}</td><td>{}</td>", eta, t);
      for (double v : spec.fem_young_over_cn) {
        std::string cell = "&ndash;";
        for (const auto& e : summary["fem_sweep"]) {
          if (num(e["eta"]) == eta && num(e["theta_deg"]) == t && num(e["young_over_cn"]) == v) {
            cell = fmt_num(e["sigma_yy_over_cn"]["mean"], 4);
          }
        }
        h += "<td>" + cell + "</td>";
      }
      h += "</tr>\n";
    }
  }
  return h + "</table>\n";
}

std::string link(const std::string& href, const std::string& text) {
  return fmt::format("<a href=\"{}\">{}</a>", html_escape(href), html_escape(text));
}

std::string crack_patterns(const CampaignSpec& spec, const json& summary, const fs::path& root) {
  std::string h = "<table class=\"cracks\"><tr><th>eta</th><th>theta</th>";
  for (const auto& m : spec.methods) h += "<th>" + m + "</th>";
  h += "</tr>\n";
  for (double eta : spec.eta) {
    for (double theta : spec.theta_deg) {
      const RunKey key{eta, 0, theta};
      h += fmt::format("<tr><td>{}</td><td>{}</td>", eta, theta);
      std::optional<meshes::Sample> sample;
      try {
        sample = meshes::read_sample(run_directory(root, key) / "sample.json");
      } catch (const std::exception&) {
      }
      for (const auto& method : spec.methods) {
        h += "<td>";
        const std::string label = run_label(key) + "/" + method;
        const json* entry = nullptr;
        for (const auto& r : summary["runs"]) {
          if (r["job"] == label) entry = &r;
        }
        if (sample && entry != nullptr && (*entry)["ok"].get<bool>()) {
          const meshes::Result result =
              meshes::read_result(run_directory(root, key) / method / "result.json");
          h += crack_pattern_svg(*sample, result);
          const auto& pvd = (*entry)["pvd"].get<std::string>();
          h += "<br>" + (pvd.empty() ? std::string("no .pvd") : link("../" + pvd, "ParaView .pvd"));
        } else {
          h += "no result";
        }
        h += "</td>";
      }
      h += "</tr>\n";
    }
  }
  return h + "</table>\n";
}

std::string runs_table(const json& summary) {
  std::string h =
      "<table><tr><th>job</th><th>sigma_yy/Cn</th><th>sigma_c/Cn</th><th>Z*</th><th>a'_c</th>"
      "<th>a'_l</th><th>a'_fn</th><th>a'_ft</th><th>A</th><th>sigma^th/Cn</th>"
      "<th>(1/V) sum f l / Cn</th><th>energy/(2 gamma B)</th><th>files</th></tr>\n";
  for (const auto& r : summary["runs"]) {
    const std::string job = r["job"].get<std::string>();
    if (!r["ok"].get<bool>()) {
      h += fmt::format("<tr class=\"fail\"><td>{}</td><td colspan=\"12\">failed</td></tr>\n",
                       html_escape(job));
      continue;
    }
    const auto& a = r["analysis"];
    const auto& pvd = r["pvd"].get<std::string>();
    std::string flat = job;
    for (char& c : flat) {
      if (c == '/') c = '_';
    }
    h += fmt::format(
        "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>"
        "<td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{} {}</td></tr>\n",
        html_escape(job), fmt_num(a["sigma_yy_over_cn"]), fmt_num(a["sigma_c_over_cn"]),
        fmt_num(a["z_star"]), fmt_num(a["a_c"]), fmt_num(a["a_l"]), fmt_num(a["a_fn"]),
        fmt_num(a["a_ft"]), fmt_num(a["model"]["anisotropy_term"]),
        fmt_num(a["sigma_th_yy_over_cn"]), fmt_num(a["sigma_exact_yy_over_cn"]),
        fmt_num(a["fragmentation_energy_over_gc_b"]),
        link("../" + job + "/result.json", "result") + " " +
            link("angular/" + flat + ".csv", "angular"),
        pvd.empty() ? std::string() : link("../" + pvd, ".pvd"));
  }
  return h + "</table>\n";
}

}  // namespace

std::vector<std::string> report_figure_names(const CampaignSpec& spec) {
  std::vector<std::string> names;
  // Same list as all_figures(), without data.
  names.push_back("strength_vs_theta");
  names.push_back("theta_c_vs_eta");
  for (const auto& m : spec.methods) names.push_back("weibull_" + m);
  for (const char* n :
       {"weibull_m_vs_eta", "hiramatsu_vs_eta", "strength_ratio", "a_c_vs_theta", "a_l_vs_theta",
        "a_fn_vs_theta", "a_ft_vs_theta", "direction_c_vs_theta", "direction_l_vs_theta",
        "direction_fn_vs_theta", "direction_ft_vs_theta", "anisotropy_term_vs_theta",
        "z_star_vs_theta", "energy_vs_theta", "p_c_distribution", "sigma_th_vs_sigma_yy"}) {
    names.push_back(n);
  }
  return names;
}

bool write_report(const CampaignSpec& spec, const json& summary, const fs::path& root) {
  const fs::path dir = root / "report";
  fs::create_directories(dir);
  write_file_atomically(dir / "summary.json", summary.dump(1) + "\n");
  write_angular_csvs(summary, dir / "angular");

  std::string figures;
  for (const PlotFigure& f : all_figures(spec, summary)) {
    std::string svg = render_figure(f, dir);
    const auto start = svg.find("<svg");
    if (start != std::string::npos) svg = svg.substr(start);
    figures += fmt::format(
        "<figure id=\"fig-{0}\" class=\"figure\">{1}<figcaption>{2} &mdash; data: "
        "<a href=\"{0}.csv\">{0}.csv</a>, <a href=\"{0}.svg\">{0}.svg</a></figcaption></figure>\n",
        f.name, svg, html_escape(f.title));
  }
  const bool passed = summary["all_passed"].get<bool>();
  std::string html;
  html += "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n";
  html += "<title>cellbreak validation report: " + html_escape(spec.name) + "</title>\n";
  html += R"(<style>
body { font-family: sans-serif; margin: 2em; color: #222; }
table { border-collapse: collapse; margin: 1em 0; font-size: 90%; }
td, th { border: 1px solid #bbb; padding: 3px 6px; text-align: left; }
tr.pass td:last-child { background: #d5f5d5; } tr.fail td { background: #f9d6d5; }
figure { display: inline-block; margin: 1em; vertical-align: top; }
figcaption { font-size: 85%; max-width: 600px; }
.banner { font-size: 130%; padding: 0.5em; }
.banner.pass { background: #d5f5d5; } .banner.fail { background: #f9d6d5; }
table.ratio td.in { background: #d5f5d5; } table.ratio td.out { background: #f9d6d5; }
</style></head><body>
)";
  html += "<h1>cellbreak: DEM and FEM on identical samples &mdash; campaign " +
          html_escape(spec.name) + "</h1>\n";
  const auto& counts = summary["counts"];
  html += fmt::format(
      "<p class=\"banner {}\">Verdict: <b>{}</b> &mdash; {} jobs, {} finished, {} failed. "
      "Every number here is in <a href=\"summary.json\">summary.json</a>.</p>\n",
      passed ? "pass" : "fail", passed ? "all checks passed" : "some checks FAILED",
      fmt_num(counts["jobs"]), fmt_num(counts["ok"]), fmt_num(counts["failed"]));
  html += "<h2 id=\"verdicts\">Verdicts (cross-method tolerances of the campaign file)</h2>\n";
  html += verdict_table(summary);
  html += "<h2 id=\"ratio-map\">FEM/DEM strength ratio map (rows eta, columns theta)</h2>\n";
  html += ratio_map(spec, summary);
  if (!spec.fem_young_over_cn.empty()) {
    html +=
        "<h2 id=\"sweep\">FEM strength sigma_yy/Cn against E/Cn (mean over "
        "configurations; the first column is the one compared with DEM)</h2>\n";
    html += sweep_table(spec, summary);
  }
  html += "<h2 id=\"observations\">The paper's observations and ours</h2>\n";
  html += observations_table(summary);
  html += "<h2 id=\"figures\">Figures</h2>\n" + figures;
  html +=
      "<h2 id=\"cracks\">Crack patterns: bond states at the peak (onset of failure), "
      "configuration 0; red: broken, orange: yielding</h2>\n";
  html += crack_patterns(spec, summary, root);
  html +=
      "<h2 id=\"runs\">Runs</h2>\n<p>Binned angular distributions of every run: "
      "<code>angular/&lt;run&gt;.csv</code>.</p>\n" +
      runs_table(summary);
  if (!summary["failed_runs"].empty()) {
    html += "<h2 id=\"failures\">Failed runs</h2><ul>\n";
    for (const auto& f : summary["failed_runs"]) {
      html += "<li>" + html_escape(f["job"].get<std::string>()) + ": " +
              html_escape(f["error"].get<std::string>()) + "</li>\n";
    }
    html += "</ul>\n";
  }
  html += "</body></html>\n";
  write_file_atomically(dir / "index.html", html);
  return passed;
}

}  // namespace cellbreak::compare
