// The sample: the one input of both methods (docs/design.md, "Samples"; docs/meshes.md).
//
// A Sample is a disk of convex, counter-clockwise Voronoi cells that index one global
// vertex list (neighbours share bit-identical points), the bond list (one bond per pair
// of cells sharing an edge), the record of how it was generated, and the material and
// loading parameters. Plain data: the invariants are checked by validate_sample()
// (sample_validation.hpp), which every reader calls. SI units, per unit thickness.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace cellbreak::meshes {

struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};

// One bond per pair of cells sharing an edge: cell_i < cell_j, the shared edge runs from
// vertex v0 to vertex v1 (v0 -> v1 is counter-clockwise around cell_i), length in m,
// unit normal pointing from cell_i to cell_j.
struct Bond {
  int cell_i = 0;
  int cell_j = 0;
  int v0 = 0;
  int v1 = 0;
  double length = 0.0;
  Vec2 normal;
};

// Bond law and bulk parameters (docs/design.md, "Units and defaults").
struct Material {
  std::string law = "plateau";  // "plateau" or "mohr-brittle"
  double cn = 10e6;             // normal (tensile) bond strength, Pa (N/m per unit length)
  double ct = 10e6;             // tangential bond strength, Pa
  double gamma = 50.0;          // surface energy, J/m^2; Gc = 2 gamma
  double mu = 0.4;              // Coulomb friction after rupture
  double density = 2700.0;      // kg/m^3
  double young = 50e9;          // FEM bulk E, Pa
  double poisson = 0.25;        // FEM bulk nu (plane stress)
};

// Loading of the Brazilian test: platens along y, load vertical.
struct Loading {
  double load_increment = 1e-4;  // DEM force increment per step, in units of Cn * d
  double time_step = 1e-7;       // DEM time step, s
  double platen_friction = 0.4;  // Coulomb friction cell-platen (both methods)
};

// How the sample was made; enough to make it again bit for bit.
struct Generation {
  double eta_target = 1.0;
  double eta_measured = 1.0;
  double stretch = 1.0;  // s of the affine map x -> x / s
  std::uint64_t seed = 0;
  int configuration = 0;
  double theta_deg = 0.0;
  int n_reference = 400;  // N0: cell count of the eta = 1 reference sample
  int n_cells = 0;        // N actually used for this eta
  int lloyd_iterations = 0;
  int boundary_segments = 128;
  double total_bond_length = 0.0;      // sum of bond lengths of this sample, m
  double reference_bond_length = 0.0;  // same for the eta = 1 reference, m
};

struct Sample {
  double diameter = 0.05;  // m; the disk is centred at the origin
  std::vector<Vec2> vertices;
  std::vector<std::vector<int>> cells;  // counter-clockwise vertex indices
  std::vector<Bond> bonds;
  Generation generation;
  Material material;
  Loading loading;
};

// Format name and version written to and required from sample.json.
inline constexpr const char* kSampleFormat = "cellbreak-sample";
inline constexpr int kSampleVersion = 1;

}  // namespace cellbreak::meshes
