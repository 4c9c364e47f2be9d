// `cellbreak compare DEMDIR FEMDIR`: the per-run analysis of one DEM and one FEM run of
// the same sample, their strength ratio and both Hiramatsu estimates (at eta = 1), judged
// with verdict(). check_pair refuses a pair that makes no sense before anything is
// analysed: the same directory twice, a result of the wrong method, results of two
// different samples, a sample without a positive Cn, diameter, area or any bond.
#pragma once

#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include "cellbreak/compare/campaign_summary.hpp"

namespace cellbreak::compare {

struct PairComparison {
  RunAnalysis dem;
  RunAnalysis fem;
  double strength_ratio = kMissing;  // sigma_yy FEM / DEM
  std::vector<Verdict> verdicts;
  bool all_passed = false;
};

// Throws InputError, one line naming the argument (DEMDIR, FEMDIR) or the result field.
void check_pair(const std::filesystem::path& dem_dir, const meshes::Result& dem,
                const std::filesystem::path& fem_dir, const meshes::Result& fem);

PairComparison compare_pair(const meshes::Result& dem, const meshes::Result& fem,
                            const Tolerances& tolerances, double bin_width_deg = 5.0);

nlohmann::json to_json(const PairComparison& comparison);

}  // namespace cellbreak::compare
