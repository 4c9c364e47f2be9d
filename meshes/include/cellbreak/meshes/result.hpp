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

// Which test ended the run's life as a structure (failure_monitor.hpp): the disk split
// into fragments, the first sustained loss of equilibrium, or none (the budget ran out).
enum class FailureCriterion { kNone, kSplit, kEquilibriumLost };
const char* to_string(FailureCriterion criterion);
FailureCriterion failure_criterion_from_string(const std::string& text, const std::string& source);

// Why a run stopped, one vocabulary for both methods: failed (and ran its steps after
// failure), the step budget, the platen's travel limit (DEM), Newton failing at the
// smallest step (FEM), or a non-finite number in the solution (both; exit code 3).
enum class StopReason {
  kFailed,
  kMaxSteps,
  kPlatenTravel,
  kNewtonFailed,
  kNonFinite,
  kIntegrationStalled
};
const char* to_string(StopReason reason);
StopReason stop_reason_from_string(const std::string& text, const std::string& source);
// The solver failed: the CLI exits with 3.
bool is_solver_failure(StopReason reason);

// State of one bond (cells i < j of the sample's bond list) at the onset of failure.
// `force` is the force exerted on cell j by cell i, summed over the bond's contact points
// (DEM) or integrated over the shared edge (FEM); f_n, f_t are its components in the bond
// frame (bond_force.hpp): f_n > 0 is compression.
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

// The strength: Fc is the largest force before the failure step (failure_monitor.hpp); the
// state described is the last one that counted for Fc (the onset of failure).
struct PeakResult {
  bool found = false;  // criterion != none
  FailureCriterion criterion = FailureCriterion::kNone;
  int failure_step = -1;              // the step at which failure was detected
  double post_failure_max_force = 0;  // largest reaction after failure (jammed fragments), N
  int fragment_count = 0;             // fragments of the cohesive graph at failure
  std::vector<double> fragment_area_fractions;  // those >= 1 % of the disk, largest first
  double split_fraction = 0.1;                  // the criterion's setting
  double force = 0;                // Fc, N (per 1 m thickness); a lower bound when !found
  double time = 0;                 // s (DEM) or load parameter (FEM)
  double platen_displacement = 0;  // m, positive when the platens approach
  int step = 0;
  double sigma_yy = 0;  // Fc / d, Pa
  double sigma_c = 0;   // 2 Fc / (pi d), Pa
  double sigma_yy_over_cn = 0;
  double sigma_c_over_cn = 0;
};

// A point where a platen touches the disk at the onset of failure (the Fc state). The limit
// load depends on which boundary vertices touch the platens (limit/), so both methods record
// theirs. `vertex` is the sample vertex the point sits at; a point inside a boundary edge (a
// FEM node between two vertices) is recorded at each end vertex of that edge, which is the
// same set of statically admissible forces for rigid cells.
enum class Platen { kBottom, kTop };
const char* to_string(Platen platen);
Platen platen_from_string(const std::string& text, const std::string& source);

struct PlatenContact {
  Platen platen = Platen::kBottom;
  int vertex = -1;  // index in the sample's vertex list (a boundary vertex)
  int cell = -1;    // the cell the platen pushes
  Vec2 position;    // current position of the point, m
  Vec2 force;       // force on the cell by the platen, N (y > 0 at the bottom platen)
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
  std::string fingerprint;           // sample_fingerprint.hpp: same sample, same text
};

// The FEM's check of its own integration of the bond law (docs/fem.md, "Integration
// error"): `error` is the run's figure up to the peak, `converged` is error <= bound. Absent
// (measured false) in DEM files and in FEM files written before it existed: no check.
struct IntegrationCheck {
  bool measured = false;
  std::string measure;  // what `error` is, in words
  double error = 0;
  double bound = 0;
  bool converged = true;
};

struct Result {
  std::string method;  // "dem" or "fem"
  std::string law;     // bond law used
  nlohmann::json solver_settings = nlohmann::json::object();
  nlohmann::json solver_statistics = nlohmann::json::object();
  // Wall-clock figures only, apart so that the rest of the file is byte-comparable.
  nlohmann::json timings = nlohmann::json::object();
  StopReason stop_reason = StopReason::kMaxSteps;
  SampleSummary sample;
  PeakResult peak;
  Energies energies;  // at the end of the run
  Energies energies_at_peak;
  std::vector<BondResult> bonds;  // same order as the sample's bond list
  // Platen contacts active at the Fc state, bottom first, then by vertex (version 3; a
  // version-2 file has none).
  std::vector<PlatenContact> platen_contacts;
  IntegrationCheck integration;  // written only when measured
  std::string curve_csv;         // relative to the result file's directory
  std::string pvd;               // likewise
};

inline constexpr const char* kResultFormat = "cellbreak-result";
inline constexpr int kResultVersion = 3;
// The oldest version the reader still accepts (it lacks platen_contacts).
inline constexpr int kResultOldestVersion = 2;

// Fills peak.sigma_* from peak.force, the diameter and Cn.
void fill_peak_stresses(PeakResult& peak, double diameter, double cn);
SampleSummary summarise_sample(const Sample& sample, const std::string& path);

}  // namespace cellbreak::meshes
