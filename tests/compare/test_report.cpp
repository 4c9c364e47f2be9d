// The campaign analysis and the report on result.json files written with meshes'
// write_result from synthetic data (synthetic_result.hpp): numbers in summary.json against
// the synthetic closed forms, every figure present with its CSV and SVG, no broken local
// link, and the page rendered by headless Chromium is not blank.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cctype>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cellbreak/compare/campaign_analysis.hpp"
#include "cellbreak/compare/campaign_layout.hpp"
#include "cellbreak/compare/child_process.hpp"
#include "cellbreak/compare/force_curves.hpp"
#include "cellbreak/compare/report_figures.hpp"
#include "cellbreak/compare/report_writer.hpp"
#include "cellbreak/compare/summary_json.hpp"
#include "cellbreak/meshes/atomic_file.hpp"
#include "cellbreak/meshes/sample_generator.hpp"
#include "cellbreak/meshes/sample_io.hpp"
#include "synthetic_result.hpp"

namespace cellbreak::compare {
namespace {

// Debian's chromium, headless, with nothing that reaches the network, a profile in `dir`
// and then `extra` arguments.
std::vector<std::string> headless_chromium(const std::filesystem::path& dir,
                                           const std::vector<std::string>& extra) {
  std::vector<std::string> argv{"/usr/bin/chromium",
                                "--headless",
                                "--no-sandbox",
                                "--disable-gpu",
                                "--disable-quic",
                                "--no-first-run",
                                "--disable-background-networking",
                                "--disable-component-update",
                                "--disable-sync",
                                "--user-data-dir=" + (dir / "profile").string()};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return argv;
}

namespace fs = std::filesystem;
using nlohmann::json;

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

CampaignSpec synthetic_spec() {
  CampaignSpec spec;
  spec.name = "synthetic";
  spec.eta = {1, 2};
  spec.configurations = 2;
  spec.theta_deg = {0, 15, 30, 45, 60, 75, 90};
  spec.n_reference = 24;
  spec.methods = {"dem", "fem"};
  return spec;
}

// Writes every run of the spec as the campaign runner would leave it.
fs::path make_synthetic_campaign(const CampaignSpec& spec) {
  const fs::path root =
      fs::temp_directory_path() / ("cellbreak_report_test_" + std::to_string(getpid()));
  fs::remove_all(root);
  for (const RunKey& run : campaign_runs(spec)) {
    meshes::GeneratorParameters p;
    p.eta = run.eta;
    p.configuration = run.configuration;
    p.theta_deg = run.theta_deg;
    p.n_reference = spec.n_reference;
    p.lloyd_iterations = 5;
    p.boundary_segments = 32;
    const meshes::Sample sample = meshes::generate_sample(p);
    const fs::path dir = run_directory(root, run);
    fs::create_directories(dir);
    meshes::write_sample(sample, dir / "sample.json");
    for (const auto& method : spec.methods) {
      testing::write_synthetic_run(sample, dir / "sample.json", method, method == "dem" ? 1.0 : 0.9,
                                   dir / method);
      write_file_atomically(dir / method / kDoneMarker, "{\"status\": \"ok\"}\n");
    }
  }
  return root;
}

class Report : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    spec_ = new CampaignSpec(synthetic_spec());
    root_ = new fs::path(make_synthetic_campaign(*spec_));
    typed_ = new CampaignSummary(analyse_campaign(*spec_, *root_));
    summary_ = new json(summary_to_json(*typed_));
    passed_ = write_report(*typed_, *root_);
  }
  static void TearDownTestSuite() {
    fs::remove_all(*root_);
    delete spec_;
    delete root_;
    delete summary_;
    delete typed_;
  }
  static CampaignSpec* spec_;
  static fs::path* root_;
  static CampaignSummary* typed_;
  static json* summary_;
  static bool passed_;
};
CampaignSpec* Report::spec_ = nullptr;
fs::path* Report::root_ = nullptr;
CampaignSummary* Report::typed_ = nullptr;
json* Report::summary_ = nullptr;
bool Report::passed_ = false;

TEST_F(Report, SummaryNumbersFollowTheSyntheticRuns) {
  const json& s = *summary_;
  EXPECT_EQ(s["counts"]["ok"], 56);
  // FEM was written 10 % weaker: the ratio is 0.9 everywhere, inside the default 15 %.
  for (const auto& r : s["strength_ratio"]) EXPECT_NEAR(r["ratio"].get<double>(), 0.9, 1e-12);
  // Mean over the 2 configurations of 1.55 + 0.01 c at eta 1: 1.555, std 0.00707.
  const auto& p = s["per_eta"][0]["dem"]["curve"][3]["sigma_yy_over_cn"];
  EXPECT_NEAR(p["mean"].get<double>(), 1.555, 1e-12);
  EXPECT_NEAR(p["std"].get<double>(), 0.01 / std::sqrt(2.0), 1e-12);
  // Hiramatsu: sigma_c = (2/pi) sigma_yy: 0.990 (DEM) and 0.891 (FEM) at eta 1, inside 0.2.
  EXPECT_NEAR(s["per_eta"][0]["dem"]["hiramatsu_sigma_c_over_cn"]["mean"].get<double>(),
              2.0 / std::numbers::pi * 1.555, 1e-12);
  EXPECT_TRUE(passed_);
  int hiramatsu_checks = 0;
  for (const auto& v : s["verdicts"]) {
    if (v["check"].get<std::string>().find("Hiramatsu") != std::string::npos) ++hiramatsu_checks;
  }
  EXPECT_EQ(hiramatsu_checks, 2);
  // ratios, theta_c (eta 2), Hiramatsu, and the limit referee's check per method
  EXPECT_EQ(s["verdicts"].size(), 14u + 1u + 2u + 2u);
  // No E/Cn sweep: each ratio verdict is on the one FEM run at the sample's E, "no limit".
  for (const auto& l : s["strength_ratio_limit"]) {
    EXPECT_EQ(l["basis"], "one E/Cn");
    EXPECT_NEAR(l["judged"].get<double>(), 0.9, 1e-12);
  }
  EXPECT_EQ(s["verdicts"][0]["check"],
            "FEM/DEM strength ratio at the sample's E (no E/Cn sweep: no limit)");
  EXPECT_TRUE(s["verdict_passed"].get<bool>());
  // theta_c at eta 2: the synthetic minimum is at 25 deg; a 15 deg grid and the parabola
  // refinement land within 3 deg, identically for both methods (FEM = 0.9 DEM).
  const double dem = s["per_eta"][1]["dem"]["theta_c"]["value"].get<double>();
  EXPECT_NEAR(dem, 25.0, 3.0);
  EXPECT_NEAR(s["theta_c_difference"][1]["difference"].get<double>(), 0.0, 1e-9);
  // Z*: the broken bonds of the strip are excluded.
  const auto& run = s["runs"][0]["analysis"];
  EXPECT_LT(run["n_cohesive_at_peak"].get<int>(), run["n_bonds"].get<int>());
  EXPECT_NEAR(run["z_star"].get<double>(),
              2.0 * run["n_cohesive_at_peak"].get<int>() / run["n_cells"].get<int>(), 1e-12);
}

TEST_F(Report, EveryFigureIsPresentWithItsData) {
  const fs::path dir = *root_ / "report";
  const std::string html = read_text(dir / "index.html");
  for (const auto& name : report_figure_names(*typed_)) {
    EXPECT_NE(html.find("id=\"fig-" + name + "\""), std::string::npos) << name;
    EXPECT_TRUE(fs::exists(dir / (name + ".svg"))) << name;
    const std::string csv = read_text(dir / (name + ".csv"));
    EXPECT_GT(std::count(csv.begin(), csv.end(), '\n'), 1) << name << " has no data";
  }
  // Inline figures and thumbnails (2 methods x 2 eta x 7 theta).
  std::size_t svgs = 0;
  for (std::size_t at = html.find("<svg"); at != std::string::npos;
       at = html.find("<svg", at + 1)) {
    ++svgs;
  }
  EXPECT_GE(svgs, report_figure_names(*typed_).size() + 28);
  EXPECT_NE(html.find("The paper's observations"), std::string::npos);
  EXPECT_TRUE(json::parse(read_text(dir / "summary.json")) == *summary_);
}

TEST_F(Report, NoBrokenLocalLink) {
  const fs::path dir = *root_ / "report";
  const std::string html = read_text(dir / "index.html");
  // Every href="..." and src="..." (a plain scan: std::regex warns under the sanitizers).
  std::vector<std::string> targets;
  for (const std::string attribute : {"href=\"", "src=\""}) {
    for (std::size_t at = html.find(attribute); at != std::string::npos;
         at = html.find(attribute, at + 1)) {
      // Only a whole attribute name: "src" inside "data-src" is not one.
      if (at > 0 && std::isalnum(static_cast<unsigned char>(html[at - 1]))) continue;
      const std::size_t begin = at + attribute.size();
      targets.push_back(html.substr(begin, html.find('"', begin) - begin));
    }
  }
  int local = 0, pvd = 0;
  for (std::string target : targets) {
    if (target.rfind("http", 0) == 0 || target.rfind("#", 0) == 0) continue;
    target = target.substr(0, target.find('#'));
    EXPECT_TRUE(fs::exists(dir / target)) << target;
    ++local;
    if (target.ends_with(".pvd")) ++pvd;
  }
  EXPECT_GT(local, 40);
  EXPECT_EQ(pvd, 56 + 28);  // runs table (every run) + thumbnails (configuration 0)
}

// Splits one data line of a figure CSV (series_id, series, x, y, err, low, high).
std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> f;
  std::stringstream in(line);
  for (std::string x; std::getline(in, x, ',');) f.push_back(x);
  return f;
}

TEST_F(Report, ForceCurvesOfBothMethodsPerSampleAreNormalisedAtFailure) {
  const fs::path dir = *root_ / "report";
  const std::string html = read_text(dir / "index.html");
  int samples = 0;
  for (const RunKey& key : campaign_runs(*spec_)) {
    const fs::path csv = dir / kForceCurveDir / (force_curve_figure_name(key) + ".csv");
    ASSERT_TRUE(fs::exists(dir / kForceCurveDir / (force_curve_figure_name(key) + ".svg")));
    const double dem = testing::synthetic_strength(key.eta, key.theta_deg, key.configuration, 1.0);
    std::map<int, std::vector<std::pair<double, double>>> series;
    std::map<int, std::string> titles;
    std::stringstream in(read_text(csv));
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
      const auto f = csv_fields(line);
      series[std::stoi(f[0])].push_back({std::stod(f[2]), std::stod(f[3])});
      titles[std::stoi(f[0])] = f[1];
    }
    // dem curve, Fc and failure, fem curve, Fc and failure (no limit.json, nothing clipped).
    ASSERT_EQ(series.size(), 6u) << csv;
    EXPECT_EQ(titles[2], "dem failure at step 2");
    EXPECT_EQ(titles[1].rfind("dem Fc = ", 0), 0u) << titles[1];
    // F / (Cn d) at failure is sigma_yy/Cn (F = Fc there): 1 x for DEM, 0.9 x for FEM; the
    // Fc marker sits at the same height (the synthetic Fc state is the failure step).
    EXPECT_NEAR(series[2][0].first, 1.0, 0);
    EXPECT_NEAR(series[2][0].second, dem, 1e-6 * dem);
    EXPECT_NEAR(series[1][0].second, dem, 1e-6 * dem);
    EXPECT_NEAR(series[5][0].second, 0.9 * dem, 1e-6 * dem);
    // DEM t = time (1e-5 (step + 1)), FEM t = step: the last rows are at 5/3 and 2.
    EXPECT_NEAR(series[0].back().first, 5.0 / 3.0, 1e-6);
    EXPECT_NEAR(series[3].back().first, 2.0, 1e-12);
    ASSERT_TRUE(
        fs::exists(dir / kForceCurveDir / (force_curve_figure_name(key) + "_displacement.svg")));
    ++samples;
  }
  EXPECT_EQ(samples, 28);
  // Linked from every run of the table (56 runs), and the first one is inline.
  std::size_t links = 0;
  for (std::size_t at = html.find(">F(t)</a>"); at != std::string::npos;
       at = html.find(">F(t)</a>", at + 1)) {
    ++links;
  }
  EXPECT_EQ(links, 56u);
  EXPECT_NE(html.find("id=\"fig-force_eta_1_config_0_theta_0\""), std::string::npos);
}

TEST_F(Report, RunTableShowsEachRunsFailureCriterionAndStopReason) {
  const std::string html = read_text(*root_ / "report" / "index.html");
  for (const LoadedRun& r : typed_->runs) {
    EXPECT_NE(html.find("<td>" + r.label + "</td><td>split (failed)</td>"), std::string::npos)
        << r.label;
  }
}

TEST(CampaignStages, RunsWithoutFailureAreCountedNotAveragedAndFailTheBudgetVerdict) {
  CampaignSpec spec;
  spec.eta = {1};
  spec.theta_deg = {0};
  spec.configurations = 3;
  spec.methods = {"dem"};
  CampaignSummary s;
  s.spec = spec;
  for (int c = 0; c < 3; ++c) {
    LoadedRun r;
    r.job.index = c;
    r.job.run = RunKey{1, c, 0};
    r.job.method = "dem";
    r.job.directory_name = "dem";
    r.ok = true;
    // Configuration 2 reached its budget (criterion none): 1.2 is only a lower bound.
    r.analysis.peak_found = c != 2;
    r.analysis.sigma_yy_over_cn = c == 2 ? 1.2 : 1.5 + 0.1 * c;
    r.criterion = c == 2 ? "none" : "split";
    s.runs.push_back(r);
  }
  s.per_eta = eta_curves(spec, s.runs);
  const ThetaPoint& p = s.per_eta[0].find("dem")->curve[0];
  EXPECT_EQ(p.runs_without_failure, 1);
  EXPECT_EQ(p.sigma_yy_over_cn.n, 2);
  EXPECT_NEAR(p.sigma_yy_over_cn.mean, 1.55, 1e-12);
  add_verdicts(s);
  const auto budget = std::find_if(s.verdicts.begin(), s.verdicts.end(), [](const Verdict& v) {
    return v.check == "every run failed within its budget";
  });
  ASSERT_NE(budget, s.verdicts.end());
  EXPECT_EQ(budget->value, 1.0);
  EXPECT_FALSE(budget->passed);
  EXPECT_TRUE(budget->in_verdict);
  EXPECT_FALSE(s.all_passed);
  EXPECT_FALSE(s.verdict_passed);
}

TEST_F(Report, RendersInHeadlessChromium) {
  if (access("/usr/bin/chromium", X_OK) != 0) GTEST_SKIP() << "chromium not installed";
  const fs::path dir = *root_ / "chromium";
  fs::create_directories(dir);
  const auto shoot = [&](const fs::path& page, const fs::path& png) {
    const std::vector<std::string> argv =
        headless_chromium(dir, {"--hide-scrollbars", "--window-size=1200,2400",
                                "--screenshot=" + png.string(), "file://" + page.string()});
    return run_child_process(argv, dir / "out.txt", dir / "err.txt", 120);
  };
  const fs::path blank = dir / "blank.html";
  std::ofstream(blank) << "<!DOCTYPE html><html><body></body></html>";
  ASSERT_TRUE(shoot(blank, dir / "blank.png").ok()) << last_line_of(dir / "err.txt");
  ASSERT_TRUE(shoot(*root_ / "report" / "index.html", dir / "report.png").ok())
      << last_line_of(dir / "err.txt");
  // A blank page compresses to almost nothing; the report (tables, plots, thumbnails) does not.
  const auto blank_size = fs::file_size(dir / "blank.png");
  const auto report_size = fs::file_size(dir / "report.png");
  EXPECT_GT(report_size, 10 * blank_size) << blank_size << " vs " << report_size;
  // The rendered DOM holds every figure.
  const std::vector<std::string> dump = headless_chromium(
      dir, {"--dump-dom", "file://" + (*root_ / "report" / "index.html").string()});
  ASSERT_TRUE(run_child_process(dump, dir / "dom.html", dir / "err.txt", 120).ok());
  const std::string dom = read_text(dir / "dom.html");
  for (const auto& name : report_figure_names(*typed_)) {
    EXPECT_NE(dom.find("id=\"fig-" + name + "\""), std::string::npos) << name;
  }
}

}  // namespace
}  // namespace cellbreak::compare

namespace cellbreak::compare {
namespace {

// The headline figure with rigid grains: each (eta, theta) line runs through the sweep in
// stiffness order and ends on its rigid-grain point at 10 x the stiffest E/Cn, beside the DEM at
// 1; the fitted limit is not drawn (the rigid grains are the limit).
TEST(HeadlineFigure, TheSweepApproachesTheRigidGrainPointAtTheRightEdge) {
  CampaignSummary s;
  s.spec.fem_young_over_cn = {5e4, 5e3};
  s.spec.tolerances.strength_ratio = 0.04;
  StrengthRatioLimit l;
  l.eta = 3;
  l.theta_deg = 60;
  l.fit.limit = 0.95;
  l.fit.points = 2;
  s.strength_ratio_limit = {l};
  SweepPoint soft, stiff, rigid;
  soft.eta = stiff.eta = rigid.eta = 3;
  soft.theta_deg = stiff.theta_deg = rigid.theta_deg = 60;
  soft.young_over_cn = 5e3;
  soft.ratio = 0.7;
  stiff.young_over_cn = 5e4;
  stiff.ratio = 0.9;
  rigid.ratio = 0.99;
  s.fem_sweep = {stiff, soft};
  s.fem_rigid = {rigid};
  const PlotFigure f = ratio_limit_figure(s);
  EXPECT_TRUE(f.log_x);
  ASSERT_EQ(f.series.size(), 4u);  // the line, the DEM, the two tolerance lines
  const PlotSeries& line = f.series[0];
  EXPECT_EQ(line.title, "eta 3 theta 60");
  EXPECT_EQ(line.x, (std::vector<double>{5e3, 5e4, 5e5}));
  EXPECT_EQ(line.y, (std::vector<double>{0.7, 0.9, 0.99}));
  EXPECT_EQ(f.series[1].title, "DEM");
  EXPECT_EQ(f.series[1].y, (std::vector<double>{1, 1}));
  EXPECT_EQ(f.series[2].y.front(), 1.04);
  // Without rigid grains: the fitted limit at the right edge instead.
  s.fem_rigid.clear();
  const PlotFigure g = ratio_limit_figure(s);
  ASSERT_EQ(g.series.size(), 4u);  // the line, its limit, the two tolerance lines
  EXPECT_EQ(g.series[0].x, (std::vector<double>{5e3, 5e4}));
  EXPECT_EQ(g.series[1].style, "yrange");
  EXPECT_EQ(g.series[1].x, (std::vector<double>{5e5}));
}

}  // namespace
}  // namespace cellbreak::compare
