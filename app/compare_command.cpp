// `cellbreak compare DEMDIR FEMDIR`, `cellbreak campaign FILE|--preset NAME -o DIR -j N`,
// `cellbreak validate` and `cellbreak report DIR`: argument parsing and range checks only;
// the work is in compare/.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <system_error>

#include <fmt/format.h>

#include "cellbreak/compare/branch_frame.hpp"
#include "cellbreak/compare/campaign_analysis.hpp"
#include "cellbreak/compare/campaign_file.hpp"
#include "cellbreak/compare/campaign_runner.hpp"
#include "cellbreak/compare/pair_comparison.hpp"
#include "cellbreak/compare/report_writer.hpp"
#include "cellbreak/compare/results_page.hpp"
#include "cellbreak/meshes/atomic_file.hpp"
#include "cellbreak/meshes/directory_lock.hpp"
#include "cellbreak/meshes/error.hpp"
#include "cellbreak/meshes/result_io.hpp"
#include "commands.hpp"
#include "git_describe.hpp"
#include "numeric_option.hpp"
#include "run_directory.hpp"

namespace cellbreak::app {

namespace {

namespace fs = std::filesystem;

// The ranges of the options (numeric_option.hpp states them in the help text).
constexpr meshes::QuantityRange kJobs{.lo = 1.0, .hi = 1024.0, .integer = true};
constexpr meshes::QuantityRange kTolerance{0.0, 1.0};
// 180 / width must also be a whole number of bins (compare::check_bin_width).
constexpr meshes::QuantityRange kBinWidthDeg{180.0 / compare::kMaxAngularBins,
                                             180.0 / compare::kMinAngularBins};

void print_verdicts(const std::vector<compare::Verdict>& verdicts) {
  for (const compare::Verdict& v : verdicts) {
    const std::string value =
        std::isfinite(v.value) ? fmt::format("{:.4g}", v.value) : std::string("missing");
    std::printf("%-32s %-20s %10s  target %g +- %g  %s%s\n", v.check.c_str(), v.where.c_str(),
                value.c_str(), v.target, v.tolerance, v.passed ? "pass" : "FAIL",
                v.in_verdict ? "" : " (beside the verdict)");
  }
}

struct CompareOptions {
  std::string dem, fem, output, csv_dir;
  double bin_width_deg = 5.0;
  compare::Tolerances tolerances;
  bool output_given = false, csv_dir_given = false;  // -o '' is an error, not "no -o"
  bool dry_run = false;
};

// A result directory argument (DEMDIR, FEMDIR): named in the message when it is not one.
void check_result_directory(const std::string& dir, const char* argument) {
  if (dir.empty()) throw InputError(fmt::format("{}: '': an empty path", argument));
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw InputError(fmt::format("{}: {}: {} (a run directory, holding result.json)", argument, dir,
                                 fs::exists(dir, ec) ? "not a directory" : "no such directory"));
  }
}

int run_compare_command(const CompareOptions& o) {
  compare::check_bin_width("--bin-width", o.bin_width_deg);
  check_result_directory(o.dem, "DEMDIR");
  check_result_directory(o.fem, "FEMDIR");
  for (const bool dry : {true, o.dry_run}) {  // all checked before any is created
    if (o.output_given) check_output_file(o.output, "-o", dry);
    if (o.csv_dir_given) check_output_directory(o.csv_dir, "--csv-dir", dry);
  }
  const meshes::Result dem = meshes::read_result(fs::path(o.dem) / "result.json");
  const meshes::Result fem = meshes::read_result(fs::path(o.fem) / "result.json");
  compare::check_pair(o.dem, dem, o.fem, fem);
  if (o.dry_run) return 0;
  const compare::PairComparison c = compare::compare_pair(dem, fem, o.tolerances, o.bin_width_deg);
  if (o.csv_dir_given) {
    for (const auto& [name, a] : {std::pair{"dem", &c.dem}, std::pair{"fem", &c.fem}}) {
      compare::write_angular_distribution_csv(
          a->distribution, fs::path(o.csv_dir) / fmt::format("angular_{}.csv", name));
    }
  }
  if (o.output_given) write_file_atomically(o.output, compare::to_json(c).dump(2) + "\n");
  for (const auto& [name, a] : {std::pair{"dem", &c.dem}, std::pair{"fem", &c.fem}}) {
    const auto& an = a->anisotropies;
    std::printf(
        "%s: sigma_yy/Cn %.4g  sigma_c/Cn %.4g  Z* %.3g  a'c %.3g  a'l %.3g  a'fn %.3g  "
        "a'ft %.3g  sigma_th/Cn %.4g  exact/Cn %.4g\n",
        name, a->sigma_yy_over_cn, a->sigma_c_over_cn, a->coordination, an.contacts.a, an.length.a,
        an.normal_force.a, an.tangential_force.a, a->sigma_th_yy_over_cn,
        a->sigma_exact_yy_over_cn);
  }
  print_verdicts(c.verdicts);
  return c.all_passed ? 0 : 1;
}

struct CampaignOptions {
  std::string file;
  std::string preset;
  std::string output;
  int threads = 1;
  bool retry_failed = false;
  bool dry_run = false;
  std::vector<std::string> jobs;  // --job: only these, and no report
};

// "cellbreak 0.1.0 (git v0.1-12-gabcdef0)", the commit left out outside a git checkout.
std::string version_text() {
  const std::string describe = CELLBREAK_GIT_DESCRIBE;
  return "cellbreak " CELLBREAK_VERSION + (describe.empty() ? "" : " (git " + describe + ")");
}

// The report of a campaign directory from its files alone: the one path of `campaign`
// (after its runs) and `report`. Returns the exit status (0 the verdict passes, 1 not).
int report_campaign(const compare::CampaignSpec& spec, const fs::path& dir,
                    const std::string& results_page = "") {
  const compare::CampaignSummary analysis = compare::analyse_campaign(spec, dir);
  const bool passed = compare::write_report(analysis, dir, version_text());
  if (!results_page.empty()) {
    compare::write_results_page(analysis, dir, results_page, version_text());
    std::printf("results page: %s\n", (fs::path(results_page) / "index.html").string().c_str());
  }
  print_verdicts(analysis.verdicts);
  int missing = 0;
  for (const compare::LoadedRun& r : analysis.runs) missing += r.error == "not run" ? 1 : 0;
  std::printf("runs: %zu jobs, %d done, %d failed, %d missing\n", analysis.runs.size(),
              static_cast<int>(analysis.runs.size()) - analysis.failed, analysis.failed - missing,
              missing);
  std::printf("report: %s\n", (dir / "report" / "index.html").string().c_str());
  std::printf("verdict (FEM/DEM ratio as E/Cn -> inf and the run checks): %s; every check: %s\n",
              passed ? "pass" : "FAILED", analysis.all_passed ? "all passed" : "some FAILED");
  return passed ? 0 : 1;
}

struct ReportOptions {
  std::string directory;
  std::string results_page;  // --results-page OUT
  bool dry_run = false;
};

// The campaign a directory holds: its campaign.json, read as strictly as a campaign file.
compare::CampaignSpec campaign_of_directory(const std::string& directory) {
  const fs::path dir = directory;
  if (!fs::is_directory(dir)) {
    throw InputError(fmt::format("CAMPAIGN_DIR: {}: not a directory", directory));
  }
  if (!fs::is_regular_file(dir / "campaign.json")) {
    throw InputError(
        fmt::format("CAMPAIGN_DIR: {}: no campaign.json (not a campaign directory)", directory));
  }
  return compare::read_campaign_file(dir / "campaign.json");
}

int run_campaign_command(const compare::CampaignSpec& spec, const CampaignOptions& o) {
  const std::vector<compare::Job> jobs = compare::select_jobs(spec, o.jobs);
  check_output_directory(o.output, "-o", o.dry_run);
  int rank = 0, ranks = 1;
  compare::rank_from_environment(rank, ranks);
  // One campaign process per rank in a directory: a second one (same rank) would redo and
  // remove the first one's runs in progress. Held until the campaign ends.
  const std::string lock_name = fmt::format(".cellbreak-campaign-rank-{}", rank);
  const auto busy = [&](const std::string& owner) {
    return InputError(fmt::format(
        "-o: {}: another campaign runs there ({}); wait for it to end or choose another "
        "directory",
        o.output, owner.empty() ? std::string("owner unknown") : "pid " + owner));
  };
  if (o.dry_run) {
    std::string owner;
    if (directory_locked(o.output, lock_name, &owner)) throw busy(owner);
    std::printf("campaign: %zu jobs, not run (--dry-run)\n", jobs.size());
    return 0;
  }
  LockAttempt attempt;
  try {
    attempt = try_lock_directory(o.output, lock_name, "campaign");
  } catch (const std::system_error& e) {
    throw InputError(fmt::format("-o: {}: the campaign directory is not writable ({})", o.output,
                                 e.code().message()));
  }
  if (!attempt.lock.held()) throw busy(attempt.owner);
  compare::RunnerOptions r;
  r.output = o.output;
  r.threads = o.threads;
  r.retry_failed = o.retry_failed;
  r.only = o.jobs;
  compare::rank_from_environment(r.rank, r.ranks);
  const auto summary = compare::run_campaign(spec, r);
  if (r.rank != 0) return 0;
  std::fprintf(stderr, "campaign: %d jobs: %d found finished, %d run now ok, %d failed now\n",
               summary.jobs, summary.skipped, summary.succeeded, summary.failed);
  if (o.jobs.empty()) return report_campaign(spec, r.output);
  // Some runs of the campaign only: no report (`cellbreak report DIR` renders it); the
  // status says whether each of them finished ok.
  int status = 0;
  for (const compare::Job& j : jobs) {
    bool ok = false;
    const fs::path dir = compare::job_directory(r.output, j);
    const bool done = compare::job_finished(dir, &ok);
    std::printf("%s: %s\n", dir.string().c_str(), done && ok ? "ok" : "failed");
    if (!(done && ok)) status = 3;
  }
  return status;
}

}  // namespace

void add_compare_commands(CLI::App& app, int& status) {
  {
    auto* cmd = app.add_subcommand(
        "compare", "Analyse one DEM and one FEM run of the same sample and compare them");
    auto o = std::make_shared<CompareOptions>();
    cmd->add_option("DEMDIR", o->dem, "Directory with the DEM result.json")->required();
    cmd->add_option("FEMDIR", o->fem, "Directory with the FEM result.json")->required();
    cmd->add_option("-o,--output", o->output, "Write the comparison as JSON to this file");
    cmd->add_option("--csv-dir", o->csv_dir, "Write the binned angular distributions here");
    add_quantity(cmd, "--bin-width", o->bin_width_deg,
                 "Angular bin width, degrees (180 / width a whole number of bins)", kBinWidthDeg)
        ->capture_default_str();
    add_quantity(cmd, "--tolerance-ratio", o->tolerances.strength_ratio,
                 "Tolerance on |FEM/DEM - 1|", kTolerance)
        ->capture_default_str();
    add_quantity(cmd, "--tolerance-hiramatsu", o->tolerances.hiramatsu_eta1,
                 "Tolerance on |sigma_c/Cn - 1| at eta = 1", kTolerance)
        ->capture_default_str();
    cmd->add_flag("--dry-run", o->dry_run,
                  "Check the options and both results (same sample, the methods claimed), "
                  "compare nothing, write nothing");
    cmd->callback([o, cmd, &status] {
      o->output_given = cmd->count("-o") > 0;
      o->csv_dir_given = cmd->count("--csv-dir") > 0;
      status = run_compare_command(*o);
    });
  }
  {
    auto* cmd = app.add_subcommand(
        "campaign", "Run a campaign (resumable, -j threads, MPI ranks) and write its report");
    auto o = std::make_shared<CampaignOptions>();
    cmd->add_option("FILE", o->file, "Campaign file (JSON, docs/campaign-file.md)");
    cmd->add_option("--preset", o->preset, "Built-in campaign: quick or paper");
    cmd->add_option("-o,--output", o->output, "Campaign directory")->required();
    add_quantity(cmd, "-j,--jobs", o->threads, "Runs at a time", kJobs)->capture_default_str();
    cmd->add_flag("--retry-failed", o->retry_failed, "Run again the jobs recorded as failed");
    cmd->add_option("--job", o->jobs,
                    "Run only this job (repeatable; e.g. eta_1/config_0/theta_30/dem, the run "
                    "table's names) and write no report");
    cmd->add_flag("--dry-run", o->dry_run,
                  "Read and check the campaign, count its jobs, run and write nothing");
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
    add_quantity(cmd, "-j,--jobs", o->threads, "Runs at a time", kJobs)->capture_default_str();
    cmd->add_flag("--dry-run", o->dry_run,
                  "Count the quick campaign's jobs, run and write nothing");
    cmd->callback(
        [o, &status] { status = run_campaign_command(compare::campaign_preset("quick"), *o); });
  }
  {
    auto* cmd = app.add_subcommand(
        "report",
        "Re-render CAMPAIGN_DIR/report/ from the campaign's files, running nothing (runs not "
        "done are reported missing)");
    auto o = std::make_shared<ReportOptions>();
    cmd->add_option("CAMPAIGN_DIR", o->directory, "Campaign directory (holds campaign.json)")
        ->required();
    cmd->add_option("--results-page", o->results_page,
                    "Also write the results in a form to keep in a repository into this "
                    "directory: summary.json, reproduction.md, campaign.json, the figures, a "
                    "small index.html listing each run's regeneration command");
    cmd->add_flag("--dry-run", o->dry_run,
                  "Read and check the directory's campaign.json, write nothing");
    cmd->callback([o, cmd, &status] {
      if (o->directory.empty()) throw InputError("CAMPAIGN_DIR: '': an empty path");
      const compare::CampaignSpec spec = campaign_of_directory(o->directory);
      // Every path checked before any is created: a refusal writes nothing.
      for (const bool dry : {true, o->dry_run}) {
        check_output_directory(fs::path(o->directory) / "report", "CAMPAIGN_DIR", dry);
        if (cmd->count("--results-page") > 0) {
          check_output_directory(o->results_page, "--results-page", dry);
        }
      }
      if (!o->results_page.empty() &&
          fs::weakly_canonical(o->results_page) == fs::weakly_canonical(o->directory)) {
        throw InputError("--results-page: " + o->results_page + ": is the campaign directory");
      }
      status = o->dry_run ? 0 : report_campaign(spec, o->directory, o->results_page);
    });
  }
}

}  // namespace cellbreak::app
