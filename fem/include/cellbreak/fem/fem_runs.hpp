// What fem/ offers: the Brazilian test of a sample by the cohesive-zone model (result.json,
// curve.csv and the ParaView series), the elastic field of an intact disk (verification
// against the closed-form solution), and a single interface between two square grains
// driven along a displacement path (verification of the bond law inside the FE model).
// deal.II and PETSc need MPI: create one MpiSession per process before any of these.
// No deal.II in this header.
#pragma once

#include <array>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "cellbreak/fem/fem_parameters.hpp"
#include "cellbreak/meshes/result.hpp"
#include "cellbreak/meshes/sample.hpp"

namespace cellbreak::fem {

// MPI (and PETSc) initialisation for the process lifetime; only one per process.
class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const;
  int size() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Runs the Brazilian test through its peak. With a non-empty `output_dir`, rank 0 writes
// result.json, curve.csv and vtk/ there. result.stop_reason is "peak-passed", "max-steps"
// or "newton-failed" (Newton failed at the smallest step; the result then holds the last
// converged state).
meshes::Result run_brazilian(const meshes::Sample& sample, const FemParameters& parameters,
                             const std::filesystem::path& output_dir,
                             const std::string& sample_path);

// Intact disk squeezed by the platens to `platen_displacement` (interfaces kept elastic, or
// the whole disk one grain when `single_grain`): the platen force and the stress
// {sigma_xx, sigma_yy, sigma_xy} (tension > 0) at `points`.
struct ElasticDiskField {
  double force = 0.0;  // top platen force, N (per 1 m thickness)
  double bottom_force = 0.0;
  std::vector<std::array<double, 3>> stress;
  int n_dofs = 0;
  double interface_stiffness = 0.0;  // K, Pa/m
};
ElasticDiskField solve_elastic_disk(const meshes::Sample& sample, const FemParameters& parameters,
                                    bool single_grain, double platen_displacement,
                                    const std::vector<meshes::Vec2>& points);

// Two square grains of side L: grain 0 = [0, L] x [-L, 0], grain 1 = [0, L] x [0, L], one
// interface on y = 0 (normal +y). The bottom edge is fixed, the top edge displaced.
struct TwoGrainSetup {
  double side = 1e-3;
  int divisions = 2;  // quads per side and grain
  meshes::Material material;
  FemParameters parameters;  // degree, alpha (K = alpha E / L), drop, viscosity, solver
};
struct TwoGrainState {
  meshes::Vec2 imposed;  // top-edge displacement
  bool converged = false;
  double sigma = 0.0;       // interface mean normal traction (tension > 0), Pa
  double tau = 0.0;         // interface mean shear traction along +x, Pa
  meshes::Vec2 force;       // force on grain 0 from grain 1 (integral of the traction), N
  double dissipated = 0.0;  // integral of w over the interface, J
  double viscous = 0.0;     // viscous dissipation so far, J
  double friction = 0.0;    // frictional work at the broken interface so far, J
  int broken_points = 0;
  int points = 0;
  double max_penetration = 0.0;  // largest closing jump -[u]_n, m
  double jump_n = 0.0;           // mean normal jump, m
  double jump_t = 0.0;           // mean tangential jump, m
};
std::vector<TwoGrainState> run_two_grain_path(const TwoGrainSetup& setup,
                                              const std::vector<meshes::Vec2>& path);

// A column of `grains` square grains of side L (verification ladder,
// docs/verification-ladder.md): grain g = [0, L] x [(g - 1) L, g L], bonded on y = 0, L, ...,
// (bond g joins grains g and g + 1, normal +y); the bottom edge y = -L fixed and the top edge
// displaced along the path, both clamped (no rotation).
struct GrainColumnSetup {
  double side = 1e-3;
  int grains = 3;
  int divisions = 2;  // quads per side and grain
  meshes::Material material;
  FemParameters parameters;
};
struct GrainColumnState {
  meshes::Vec2 imposed;  // top-edge displacement
  bool converged = false;
  // Per interface (bond order): the force on the upper grain by the lower one, N; in
  // tension its y component is negative, in shear along +x its x component is negative.
  std::vector<meshes::Vec2> interface_force;
  int broken_points = 0;
};
std::vector<GrainColumnState> run_grain_column_path(const GrainColumnSetup& setup,
                                                    const std::vector<meshes::Vec2>& path);

}  // namespace cellbreak::fem
