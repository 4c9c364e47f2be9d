// `cellbreak limit SAMPLE -o DIR [--contacts RUN | --contact-gap G]`: the rigid-plastic limit
// load of a sample by linear programming (limit/, docs/limit.md) for the platen contacts a run
// recorded at its Fc state or for the sample's initial contacts. Argument checks only here.
#include <cstdio>
#include <filesystem>
#include <memory>

#include <fmt/format.h>

#include "cellbreak/limit/contact_set.hpp"
#include "cellbreak/limit/limit_load.hpp"
#include "cellbreak/limit/limit_output.hpp"
#include "cellbreak/meshes/error.hpp"
#include "cellbreak/meshes/result_io.hpp"
#include "cellbreak/meshes/sample_fingerprint.hpp"
#include "cellbreak/meshes/sample_io.hpp"
#include "commands.hpp"
#include "numeric_option.hpp"
#include "run_directory.hpp"

namespace cellbreak::app {

namespace {

namespace fs = std::filesystem;

// The gap is a length in m; 1 m is far beyond any sample the generator makes.
constexpr meshes::QuantityRange kContactGap{0.0, 1.0};
constexpr meshes::QuantityRange kFriction{0.0, 10.0};

struct LimitOptions {
  std::string sample;
  std::string contacts;     // a run directory or its result.json
  double contact_gap = -1;  // m; negative: not given (the default gap, docs/limit.md)
  double platen_friction = -1;
  std::string output;
  std::string lp = "barrier";
  std::string bond_states = "intact";
  bool overwrite = false;
  bool dry_run = false;
};

fs::path result_file(const std::string& given) {
  if (given.empty()) throw InputError("--contacts: empty path");
  const fs::path p(given);
  std::error_code ec;
  return fs::is_directory(p, ec) ? p / "result.json" : p;
}

int run_limit(const LimitOptions& o) {
  if (o.output.empty()) throw InputError("-o: empty path");
  const meshes::Sample sample = meshes::read_sample(o.sample);
  limit::LimitProblem problem;
  if (o.lp != "barrier" && o.lp != "dual-simplex") {
    throw InputError("--lp: expected 'barrier' or 'dual-simplex' (got '" + o.lp + "')");
  }
  problem.algorithm =
      o.lp == "barrier" ? limit::LpAlgorithm::kBarrier : limit::LpAlgorithm::kDualSimplex;
  if (o.bond_states != "intact" && o.bond_states != "intact-or-broken") {
    throw InputError("--bond-states: expected 'intact' or 'intact-or-broken' (got '" +
                     o.bond_states + "')");
  }
  problem.broken_friction = o.bond_states == "intact-or-broken";
  problem.platen_friction =
      o.platen_friction >= 0 ? o.platen_friction : sample.loading.platen_friction;
  limit::ContactOrigin origin;
  if (!o.contacts.empty()) {
    const fs::path path = result_file(o.contacts);
    const meshes::Result run = meshes::read_result(path);
    if (run.sample.fingerprint != meshes::sample_fingerprint(sample)) {
      throw InputError(fmt::format("--contacts: {}: a result of another sample than {}",
                                   path.string(), o.sample));
    }
    problem.contacts = limit::contacts_from_result(sample, run.platen_contacts, path.string());
    origin.source = "result";
    origin.result = path.string();
  } else {
    origin.gap = o.contact_gap >= 0 ? o.contact_gap
                                    : limit::kDefaultContactGapOverDiameter * sample.diameter;
    problem.contacts = limit::initial_contacts(sample, origin.gap);
  }
  limit::check_limit_problem(sample, problem,
                             o.contacts.empty() ? o.sample + ": initial contacts" : o.contacts);
  const RunDirectoryClaim claim =
      claim_run_directory(o.output, "limit", sample, o.overwrite, o.dry_run);
  if (o.dry_run) return 0;
  const limit::LimitSolution solution = limit::solve_limit_load(sample, problem, o.sample);
  const meshes::LimitResult result =
      limit::make_limit_result(sample, o.sample, problem, solution, origin);
  limit::write_limit_files(sample, solution, result, o.output);
  std::printf(
      "cellbreak limit: %s: %s, F_limit %.6g N (sigma_yy/Cn %.6g, sigma_c/Cn %.6g), %zu platen "
      "contacts (%s), LP %d x %d, %d iterations, %.3f s\n",
      o.output.c_str(), result.status.c_str(), result.force, result.sigma_yy_over_cn,
      result.sigma_c_over_cn, problem.contacts.size(), origin.source.c_str(), solution.rows,
      solution.columns, solution.iterations, solution.seconds);
  return 0;
}

}  // namespace

void add_limit_command(CLI::App& app, int& status) {
  auto o = std::make_shared<LimitOptions>();
  CLI::App* cmd = app.add_subcommand(
      "limit", "Rigid-plastic limit load of a sample by linear programming, and its mechanism");
  cmd->add_option("sample", o->sample, "sample.json")->required();
  auto* contacts = cmd->add_option(
      "--contacts", o->contacts,
      "A dem or fem run (directory or result.json) whose platen contacts at Fc are used");
  auto* gap = add_quantity(cmd, "--contact-gap", o->contact_gap,
                           "Initial contacts: boundary vertices within this gap (m) of the lowest "
                           "and highest vertex (default 1e-6 d, the DEM's viability gap)",
                           kContactGap);
  contacts->excludes(gap);
  add_quantity(cmd, "--platen-friction", o->platen_friction,
               "Coulomb friction at the platens (default: the sample's)", kFriction);
  cmd->add_option("--lp", o->lp,
                  "LP algorithm: barrier (interior point; fast, exact to 1e-9 Cn d) or "
                  "dual-simplex (the reference path)")
      ->capture_default_str();
  cmd->add_option("--bond-states", o->bond_states,
                  "intact (the law's caps: exact when no bond breaks before the limit) or "
                  "intact-or-broken (each point may also be a broken Coulomb contact: an upper "
                  "bound whatever breaks)")
      ->capture_default_str();
  cmd->add_option("-o,--output", o->output, "Output directory")->required();
  cmd->add_flag("--overwrite", o->overwrite, "Replace another run's files in the directory");
  cmd->add_flag("--dry-run", o->dry_run, "Check every input and exit (0 or 2) without solving");
  cmd->callback([o, &status] { status = run_limit(*o); });
}

}  // namespace cellbreak::app
