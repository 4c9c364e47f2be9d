// `cellbreak compare DEMDIR FEMDIR`, `cellbreak campaign FILE|--preset NAME -o DIR -j N`
// and `cellbreak validate`: argument parsing only; the work is in compare/.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "cellbreak/compare/branch_frame.hpp"
#include "cellbreak/compare/campaign_analysis.hpp"
#include "cellbreak/compare/campaign_file.hpp"
#include "cellbreak/compare/campaign_runner.hpp"
#include "cellbreak/compare/report_writer.hpp"
#include "cellbreak/compare/run_analysis.hpp"
#include "cellbreak/meshes/atomic_file.hpp"
#include "cellbreak/meshes/error.hpp"
#include "cellbreak/meshes/result_io.hpp"
#include "commands.hpp"

namespace cellbreak::app {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

void print_verdicts(const json& verdicts) {
  for (const auto& v : verdicts) {
    const std::string value = v["value"].is_number()
                                  ? fmt::format("{:.4g}", v["value"].get<double>())
                                  : std::string("missing");
    std::printf("%-32s %-20s %10s  target %g +- %g  %s\n", v["check"].get<std::string>().c_str(),
                v["where"].get<std::string>().c_str(), value.c_str(), v["target"].get<double>(),
                v["tolerance"].get<double>(), v["passed"].get<bool>() ? "pass" : "FAIL");
  }
}

struct CampaignOptions {
  std::string file;
  std::string preset;
  std::string output;
  int threads = 1;
  bool retry_failed = false;
};

int run_campaign_command(const compare::CampaignSpec& spec, const CampaignOptions& o) {
  compare::RunnerOptions r;
  r.output = o.output;
  r.threads = o.threads;
  r.retry_failed = o.retry_failed;
  compare::rank_from_environment(r.rank, r.ranks);
  const auto summary = compare::run_campaign(spec, r);
  if (r.rank != 0) return 0;
  std::fprintf(stderr, "campaign: %d jobs: %d found finished, %d run now ok, %d failed now\n",
               summary.jobs, summary.skipped, summary.succeeded, summary.failed);
  const json analysis = compare::analyse_campaign(spec, r.output);
  const bool passed = compare::write_report(spec, analysis, r.output);
  print_verdicts(analysis["verdicts"]);
  std::printf("report: %s\n", (fs::path(o.output) / "report" / "index.html").string().c_str());
  std::printf("verdict: %s\n", passed ? "all checks passed" : "some checks FAILED");
  return passed ? 0 : 1;
}

}  // namespace

void add_compare_commands(CLI::App& app, int& status) {
  {
    auto* cmd = app.add_subcommand(
        "compare", "Analyse one DEM and one FEM run of the same sample and compare them");
    auto dem = std::make_shared<std::string>();
    auto fem = std::make_shared<std::string>();
    auto out = std::make_shared<std::string>();
    auto csv = std::make_shared<std::string>();
    auto bin = std::make_shared<double>(5.0);
    auto tol = std::make_shared<compare::Tolerances>();
    cmd->add_option("DEMDIR", *dem, "Directory with the DEM result.json")->required();
    cmd->add_option("FEMDIR", *fem, "Directory with the FEM result.json")->required();
    cmd->add_option("-o,--output", *out, "Write the comparison as JSON to this file");
    cmd->add_option("--csv-dir", *csv, "Write the binned angular distributions here");
    cmd->add_option("--bin-width", *bin, "Angular bin width, degrees")->capture_default_str();
    cmd->add_option("--tolerance-ratio", tol->strength_ratio, "Tolerance on |FEM/DEM - 1|")
        ->capture_default_str();
    cmd->add_option("--tolerance-hiramatsu", tol->hiramatsu_eta1,
                    "Tolerance on |sigma_c/Cn - 1| at eta = 1")
        ->capture_default_str();
    cmd->callback([=, &status] {
      if (tol->strength_ratio < 0 || tol->hiramatsu_eta1 < 0) {
        throw InputError("--tolerance-*: must be >= 0");
      }
      const json j = compare::compare_pair(*dem, *fem, *tol, *bin);
      if (!csv->empty()) {
        fs::create_directories(*csv);
        for (const auto& [name, dir] : {std::pair{"dem", *dem}, std::pair{"fem", *fem}}) {
          const auto result = meshes::read_result(fs::path(dir) / "result.json");
          const auto a = compare::analyse_run(result, *bin);
          compare::write_angular_distribution_csv(
              a.distribution, fs::path(*csv) / fmt::format("angular_{}.csv", name));
        }
      }
      if (!out->empty()) write_file_atomically(*out, j.dump(2) + "\n");
      for (const char* m : {"dem", "fem"}) {
        const auto& a = j[m];
        std::printf(
            "%s: sigma_yy/Cn %.4g  sigma_c/Cn %.4g  Z* %.3g  a'c %.3g  a'l %.3g  a'fn %.3g  "
            "a'ft %.3g  sigma_th/Cn %.4g  exact/Cn %.4g\n",
            m, a["sigma_yy_over_cn"].get<double>(), a["sigma_c_over_cn"].get<double>(),
            a["z_star"].get<double>(), a["a_c"].get<double>(), a["a_l"].get<double>(),
            a["a_fn"].get<double>(), a["a_ft"].get<double>(),
            a["sigma_th_yy_over_cn"].get<double>(), a["sigma_exact_yy_over_cn"].get<double>());
      }
      print_verdicts(j["verdicts"]);
      status = j["all_passed"].get<bool>() ? 0 : 1;
    });
  }
  {
    auto* cmd = app.add_subcommand(
        "campaign", "Run a campaign (resumable, -j threads, MPI ranks) and write its report");
    auto o = std::make_shared<CampaignOptions>();
    cmd->add_option("FILE", o->file, "Campaign file (JSON, docs/campaign-file.md)");
    cmd->add_option("--preset", o->preset, "Built-in campaign: quick or paper");
    cmd->add_option("-o,--output", o->output, "Campaign directory")->required();
    cmd->add_option("-j,--jobs", o->threads, "Runs at a time")->capture_default_str();
    cmd->add_flag("--retry-failed", o->retry_failed, "Run again the jobs recorded as failed");
    cmd->callback([o, &status] {
      if (o->file.empty() == o->preset.empty()) {
        throw InputError("campaign: give exactly one of FILE and --preset NAME");
      }
      const auto spec = o->file.empty() ? compare::campaign_preset(o->preset)
                                        : compare::read_campaign_file(o->file);
      status = run_campaign_command(spec, *o);
    });
  }
  {
    auto* cmd = app.add_subcommand(
        "validate", "The quick campaign (DEM and FEM) and its report in ./cellbreak-validation/");
    auto o = std::make_shared<CampaignOptions>();
    o->output = "cellbreak-validation";
    o->threads = 2;
    cmd->add_option("-o,--output", o->output, "Campaign directory")->capture_default_str();
    cmd->add_option("-j,--jobs", o->threads, "Runs at a time")->capture_default_str();
    cmd->callback(
        [o, &status] { status = run_campaign_command(compare::campaign_preset("quick"), *o); });
  }
}

}  // namespace cellbreak::app
