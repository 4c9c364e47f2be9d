#include "cellbreak/compare/pair_comparison.hpp"

#include <cmath>

#include <fmt/format.h>

#include "cellbreak/compare/summary_json.hpp"
#include "cellbreak/meshes/error.hpp"

namespace cellbreak::compare {

namespace fs = std::filesystem;

namespace {

void check_run(const std::string& argument, const fs::path& dir, const meshes::Result& r,
               const std::string& method) {
  const std::string where = fmt::format("{} {}: ", argument, (dir / "result.json").string());
  if (r.method != method) {
    throw InputError(fmt::format("{}method: '{}', expected '{}'", where, r.method, method));
  }
  const auto positive = [&](const char* field, double v) {
    if (!(std::isfinite(v) && v > 0)) {
      throw InputError(fmt::format("{}{}: {} (must be finite and > 0)", where, field, v));
    }
  };
  positive("sample.material.cn", r.sample.material.cn);
  positive("sample.diameter", r.sample.diameter);
  positive("sample.area", r.sample.area);
  if (r.sample.n_cells <= 0) {
    throw InputError(fmt::format("{}sample.n_cells: {} (must be > 0)", where, r.sample.n_cells));
  }
  if (r.bonds.empty()) throw InputError(where + "bonds: empty (a run needs at least one bond)");
}

}  // namespace

void check_pair(const fs::path& dem_dir, const meshes::Result& dem, const fs::path& fem_dir,
                const meshes::Result& fem) {
  std::error_code ec;
  if (fs::equivalent(dem_dir, fem_dir, ec)) {
    throw InputError(
        fmt::format("FEMDIR {}: the same directory as DEMDIR (give one DEM and one "
                    "FEM run of the same sample)",
                    fem_dir.string()));
  }
  check_run("DEMDIR", dem_dir, dem, "dem");
  check_run("FEMDIR", fem_dir, fem, "fem");
  if (dem.sample.fingerprint != fem.sample.fingerprint) {
    throw InputError(fmt::format(
        "FEMDIR {}: sample.fingerprint: {} differs from DEMDIR's {} (not the same sample)",
        (fem_dir / "result.json").string(), fem.sample.fingerprint, dem.sample.fingerprint));
  }
}

PairComparison compare_pair(const meshes::Result& dem, const meshes::Result& fem,
                            const Tolerances& tol, double bin_width_deg) {
  PairComparison c;
  c.dem = analyse_run(dem, bin_width_deg);
  c.fem = analyse_run(fem, bin_width_deg);
  if (c.dem.sigma_yy_over_cn > 0)
    c.strength_ratio = c.fem.sigma_yy_over_cn / c.dem.sigma_yy_over_cn;
  c.verdicts.push_back(
      verdict("FEM/DEM strength ratio", "pair", c.strength_ratio, 1.0, tol.strength_ratio));
  if (std::abs(c.dem.eta - 1.0) < 1e-12) {
    c.verdicts.push_back(verdict("Hiramatsu sigma_c/Cn at eta 1", "dem", c.dem.sigma_c_over_cn, 1.0,
                                 tol.hiramatsu_eta1));
    c.verdicts.push_back(verdict("Hiramatsu sigma_c/Cn at eta 1", "fem", c.fem.sigma_c_over_cn, 1.0,
                                 tol.hiramatsu_eta1));
  }
  c.all_passed = true;
  for (const Verdict& v : c.verdicts) c.all_passed = c.all_passed && v.passed;
  return c;
}

nlohmann::json to_json(const PairComparison& c) {
  nlohmann::json j;
  j["dem"] = run_analysis_to_json(c.dem);
  j["fem"] = run_analysis_to_json(c.fem);
  j["strength_ratio"] = number_or_null(c.strength_ratio);
  j["verdicts"] = nlohmann::json::array();
  for (const Verdict& v : c.verdicts) j["verdicts"].push_back(to_json(v));
  j["all_passed"] = c.all_passed;
  return j;
}

}  // namespace cellbreak::compare
