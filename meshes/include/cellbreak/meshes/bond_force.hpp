// The one convention for bond forces in every output of both methods (result.json, the
// interfaces .vtp, the DEM's bonds .vtp): the frame of bond (cell_i, cell_j) has n, the unit
// normal of the shared edge from cell_i to cell_j, and t = n turned +90 degrees; the force is
// the one exerted on cell_j by cell_i; f_n = f.n (> 0 when cell_i pushes cell_j along n,
// i.e. compression) and f_t = f.t.
#pragma once

#include "cellbreak/meshes/sample.hpp"

namespace cellbreak::meshes {

struct BondForceComponents {
  double f_n = 0.0;  // compression > 0
  double f_t = 0.0;
};

inline Vec2 bond_tangent(Vec2 normal) {
  return {-normal.y, normal.x};
}

inline BondForceComponents bond_force_components(Vec2 force_on_j, Vec2 normal) {
  const Vec2 t = bond_tangent(normal);
  return {force_on_j.x * normal.x + force_on_j.y * normal.y,
          force_on_j.x * t.x + force_on_j.y * t.y};
}

}  // namespace cellbreak::meshes
