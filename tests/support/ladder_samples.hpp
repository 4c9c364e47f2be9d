// The samples of the verification ladder (docs/verification-ladder.md): the column of three
// square cells of rungs 1 and 2, and the Brazilian rung's 4-gon "disk" standing on a vertex,
// cut in two by an inclined chord through its centre, between frictionless platens (accepted
// by validate_sample, so both Brazilian drivers take it). Header-only, used by the tests and by
// bench/bench_ladder.cpp.
#pragma once

#include <cmath>

#include "cellbreak/meshes/sample.hpp"

namespace cellbreak::testing {

// Three squares [0, L] x [kL, (k+1)L], k = 0, 1, 2, bonded along y = L and y = 2L
// (bond k joins cells k and k + 1, normal +y).
inline meshes::Sample dem_column_sample(double side, const meshes::Material& material) {
  meshes::Sample s;
  s.diameter = 3 * side;
  for (int k = 0; k <= 3; ++k) {
    s.vertices.push_back({0, k * side});
    s.vertices.push_back({side, k * side});
  }
  for (int k = 0; k < 3; ++k) s.cells.push_back({2 * k, 2 * k + 1, 2 * k + 3, 2 * k + 2});
  // the shared edge runs from (L, (k+1)L) to (0, (k+1)L) counter-clockwise around cell k
  for (int k = 0; k < 2; ++k) s.bonds.push_back({k, k + 1, 2 * k + 3, 2 * k + 2, side, {0, 1}});
  s.material = material;
  return s;
}

// The 4-gon "disk" standing on a vertex (a square with its diagonals along x and y, tips at
// (0, -R), (R, 0), (0, R), (-R, 0), R = d / 2) cut by the chord through the centre at the
// angle alpha, tan alpha = k in (0, 1), from P1 = -P2 to P2 = (R, k R) / (1 + k): cell 0 below
// the chord (bottom and right tips), cell 1 above it (top and left tips); one bond, normal
// (-sin alpha, cos alpha) from cell 0 to cell 1. Each cell touches one platen only.
inline meshes::Sample diamond_chord_sample(double k = 0.5, double diameter = 0.05) {
  meshes::Sample s;
  s.diameter = diameter;
  const double r = 0.5 * diameter;
  const meshes::Vec2 p2{r / (1 + k), k * r / (1 + k)};
  // 0 bottom, 1 right, 2 top, 3 left, 4 P1, 5 P2
  s.vertices = {{0, -r}, {r, 0}, {0, r}, {-r, 0}, {-p2.x, -p2.y}, p2};
  s.cells = {{4, 0, 1, 5}, {5, 2, 3, 4}};
  const double c = 1 / std::sqrt(1 + k * k);
  s.bonds = {{0, 1, 5, 4, 2 * std::hypot(p2.x, p2.y), {-k * c, c}}};
  s.generation.boundary_segments = 4;
  s.generation.n_cells = 2;
  s.generation.total_bond_length = s.bonds[0].length;
  s.generation.reference_bond_length = s.bonds[0].length;
  s.loading.platen_friction = 0.0;
  return s;
}

// Its rigid-plastic strength (docs/verification-ladder.md): the chord slides at the shear
// cap under the compression the platens put through it, Fc = Ct d (1 + k^2) / (k (1 + k)).
inline double diamond_chord_strength(const meshes::Sample& s, double k = 0.5) {
  return s.material.ct * s.diameter * (1 + k * k) / (k * (1 + k));
}

}  // namespace cellbreak::testing
