// The project's bond-force convention until meshes/bond_force.hpp is merged: frame n from
// cell_i to cell_j, t = n turned +90 degrees, force exerted on cell_j by cell_i; f_n = f.n
// (compression > 0), f_t = f.t.
#pragma once

#include "cellbreak/meshes/sample.hpp"

namespace cellbreak::fem {

struct BondForceComponents {
  double f_n = 0.0;
  double f_t = 0.0;
};

inline BondForceComponents bond_force_components(meshes::Vec2 force_on_j, meshes::Vec2 normal) {
  const meshes::Vec2 t{-normal.y, normal.x};
  return {force_on_j.x * normal.x + force_on_j.y * normal.y,
          force_on_j.x * t.x + force_on_j.y * t.y};
}

}  // namespace cellbreak::fem
