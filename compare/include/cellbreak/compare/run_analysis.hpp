// Everything compare/ derives from one result.json (docs/compare.md, "Per-run analysis"):
// sigma_yy/Cn and sigma_c/Cn, Z* over the bonds cohesive at the peak, <d_cl>, the
// branch-frame anisotropies, eq:micro_model with its terms, the exact granular stress,
// the fragmentation energy, and the binned angular distributions.
#pragma once

#include <filesystem>

#include <nlohmann/json.hpp>

#include "cellbreak/compare/micro_stress_model.hpp"

namespace cellbreak::compare {

struct RunAnalysis {
  std::string method;
  double eta = 0;
  double theta_deg = 0;
  int configuration = 0;
  bool peak_found = false;  // peak.criterion != none: a strength, not a lower bound
  // The FEM's check of its own integration (result.json "integration"; absent: not measured,
  // counted as converged). A run over its bound has a strength nobody should average.
  bool integration_measured = false;
  bool integration_converged = true;
  double integration_error = 0;
  double integration_bound = 0;
  // A strength a campaign may use: a failure, integrated within the run's bound.
  bool has_strength() const { return peak_found && integration_converged; }
  double cn = 0;  // Pa
  double sigma_yy_over_cn = 0;
  double sigma_c_over_cn = 0;
  int n_cells = 0;
  int n_bonds = 0;
  int n_cohesive = 0;             // N*_c
  double coordination = 0;        // Z* = 2 N*_c / N_cl
  double mean_cell_diameter = 0;  // <d_cl>, m
  BranchFrameAnisotropies anisotropies;
  MicroStressModel model;
  double sigma_th_yy_over_cn = 0;
  double sigma_exact_yy_over_cn = 0;          // over the cohesive bonds (the model's set)
  double sigma_exact_all_yy_over_cn = 0;      // over every loaded bond
  double fragmentation_energy = 0;            // bond dissipation at the end of the run, J
  double fragmentation_energy_over_gc_b = 0;  // divided by 2 gamma * total bond length
  AngularDistribution distribution;
};

RunAnalysis analyse_run(const meshes::Result& result, double bin_width_deg = 5.0);

// Deterministic JSON of the scalars (no paths, no timings), and the binned distributions
// when `with_distribution` (a campaign's summary leaves them out: they are its report's
// angular/<run>.csv, and 3.5 kB per run).
nlohmann::json run_analysis_to_json(const RunAnalysis& analysis, bool with_distribution = true);

}  // namespace cellbreak::compare
