// The result of one Brazilian test by either method (docs/file-formats.md): the peak
// (onset of failure), energies, per-bond state at the peak, solver settings and
// statistics, and the paths of curve.csv and the .pvd series. Written by dem/ and fem/,
// read by compare/ (result_io.hpp). Forces per unit thickness, N/m... per unit length
// of the disk axis: all forces are in N for the plane problem of thickness 1 m.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cellbreak/meshes/sample.hpp"

namespace cellbreak::meshes {

enum class BondStateKind { kIntact, kYielding, kBroken };
const char* to_string(BondStateKind state);
BondStateKind bond_state_from_string(const std::string& text, const std::string& source);

// State of one bond (cells i < j of the sample's bond list) at the peak. `force` is the
// force exerted on cell i by cell j, summed over the bond's contact points (DEM) or
// integrated over the shared edge (FEM); f_n = -dot(force, normal) > 0 is compression.
struct BondResult {
  int cell_i = 0;
  int cell_j = 0;
  BondStateKind state = BondStateKind::kIntact;
  Vec2 force;
  Vec2 branch;        // centroid i -> centroid j at the peak
  double length = 0;  // bond length (sample), m
  double w = 0;       // dissipated work per unit length, J/m^2 (averaged over the bond)
  double f_n = 0;     // normal force, compression > 0, N
  double f_t = 0;     // tangential force, N
  // Filled by laws that break bonds before the peak (mohr-brittle): the applied load at
  // which the bond broke (negative when it did not) and the mode ("tension"/"shear").
  double broke_at_load = -1.0;
  std::string break_mode;
};

struct PeakResult {
  bool found = false;              // false when the run ended before equilibrium was lost
  double force = 0;                // Fc, N (per 1 m thickness); a lower bound when !found
  double time = 0;                 // s (DEM) or load parameter (FEM)
  double platen_displacement = 0;  // m, positive when the platens approach
  int step = 0;
  double sigma_yy = 0;  // Fc / d, Pa
  double sigma_c = 0;   // 2 Fc / (pi d), Pa
  double sigma_yy_over_cn = 0;
  double sigma_c_over_cn = 0;
};

struct Energies {
  double platen_work = 0;
  double kinetic = 0;
  double elastic = 0;
  double bond_dissipation = 0;
  double friction_dissipation = 0;
  double impact_loss = 0;
  double viscous = 0;
};

struct SampleSummary {
  std::string path;
  double diameter = 0;
  double eta_target = 0;
  double eta_measured = 0;
  double theta_deg = 0;
  int configuration = 0;
  int n_cells = 0;
  int n_bonds = 0;
  double total_bond_length = 0;
  Material material;
  std::vector<Vec2> cell_centroids;  // at t = 0, for the analysis' volume and branches
  double area = 0;                   // disk (boundary polygon) area, m^2
};

struct Result {
  std::string method;  // "dem" or "fem"
  std::string law;     // bond law used
  nlohmann::json solver_settings = nlohmann::json::object();
  nlohmann::json solver_statistics = nlohmann::json::object();
  std::string stop_reason;
  SampleSummary sample;
  PeakResult peak;
  Energies energies;  // at the end of the run
  Energies energies_at_peak;
  std::vector<BondResult> bonds;  // same order as the sample's bond list
  std::string curve_csv;          // relative to the result file's directory
  std::string pvd;                // likewise
};

inline constexpr const char* kResultFormat = "cellbreak-result";
inline constexpr int kResultVersion = 1;

// Fills peak.sigma_* from peak.force, the diameter and Cn.
void fill_peak_stresses(PeakResult& peak, double diameter, double cn);
SampleSummary summarise_sample(const Sample& sample, const std::string& path);

}  // namespace cellbreak::meshes
