// The FEM side of the verification ladder (docs/verification-ladder.md): the column of three
// square grains with clamped end edges (tension, shear) through fem::run_grain_column_path,
// and the Brazilian rung through fem::run_brazilian, each at a given E/Cn. Header-only, used
// by tests/fem/test_ladder.cpp and bench/bench_ladder.cpp (which hold the MpiSession).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "cellbreak/fem/fem_runs.hpp"
#include "cellbreak/fem/interface_law.hpp"
#include "cellbreak/meshes/sample.hpp"

namespace cellbreak::testing {

enum class FemColumnLoading { kTension, kShear };

struct FemColumnFigures {
  double limit = 0.0;  // the largest force both interfaces carried at once, N
  bool converged = true;
};

// The column's top edge moved along y (tension) or x (shear) in `steps` equal steps up to
// `reach` times the elastic displacement at the cap (grains and penalty springs in series),
// never past half the opening at rupture 2 gamma / Cn: the peak is the plateau at first
// full yield, long before rupture.
inline FemColumnFigures fem_column_limit(FemColumnLoading loading, double side,
                                         const meshes::Material& material,
                                         const fem::FemParameters& parameters, double reach = 40,
                                         int steps = 200) {
  fem::GrainColumnSetup setup;
  setup.side = side;
  setup.grains = 3;
  setup.material = material;
  setup.parameters = parameters;
  const bool tension = loading == FemColumnLoading::kTension;
  const double cap = tension ? material.cn : material.ct;
  const double stiffness = fem::interface_law_for(material, parameters, side).stiffness;  // K
  const double shear_modulus = material.young / (2 * (1 + material.poisson));
  const double grains =
      parameters.grains == "rigid" ? 0.0 : 3 * side / (tension ? material.young : shear_modulus);
  const double elastic = cap * (grains + 2 / stiffness);
  const double end = std::min(reach * elastic, material.gamma / material.cn);
  std::vector<meshes::Vec2> path;
  for (int i = 1; i <= steps; ++i) {
    const double u = end * i / steps;
    path.push_back(tension ? meshes::Vec2{0, u} : meshes::Vec2{u, 0});
  }
  FemColumnFigures f;
  for (const fem::GrainColumnState& s : fem::run_grain_column_path(setup, path)) {
    f.converged = f.converged && s.converged;
    double carried = std::numeric_limits<double>::max();
    for (const meshes::Vec2& force : s.interface_force)
      carried = std::min(carried, tension ? -force.y : -force.x);
    f.limit = std::max(f.limit, carried);
  }
  return f;
}

// The Brazilian rung by the FEM's own driver with the grains' E = ratio * Cn, nothing written.
inline meshes::Result fem_brazilian_rung(meshes::Sample sample, double ratio,
                                         const fem::FemParameters& parameters) {
  sample.material.young = ratio * sample.material.cn;
  return fem::run_brazilian(sample, parameters, "", "ladder");
}

}  // namespace cellbreak::testing
