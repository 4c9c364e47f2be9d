// Small samples built by hand for tests: a 2 x 2 grid of square cells inscribed in the
// disk (corners on the circle), with its four bonds, and a strip of rectangular cells side
// by side along x. Header-only, tests only.
#pragma once

#include <cmath>
#include <vector>

#include "cellbreak/meshes/sample.hpp"

namespace cellbreak::testing {

inline meshes::Sample two_by_two_sample(double diameter = 0.05) {
  meshes::Sample s;
  s.diameter = diameter;
  const double a = 0.5 * diameter / std::sqrt(2.0);  // corners on the circle
  // vertex k = 3 * row + col, row and col in {0, 1, 2} from the bottom-left corner
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) s.vertices.push_back({(col - 1) * a, (row - 1) * a});
  }
  auto v = [](int row, int col) { return 3 * row + col; };
  // cells 0 (bottom-left), 1 (bottom-right), 2 (top-left), 3 (top-right), CCW
  s.cells = {{v(0, 0), v(0, 1), v(1, 1), v(1, 0)},
             {v(0, 1), v(0, 2), v(1, 2), v(1, 1)},
             {v(1, 0), v(1, 1), v(2, 1), v(2, 0)},
             {v(1, 1), v(1, 2), v(2, 2), v(2, 1)}};
  // bonds: v0 -> v1 counter-clockwise around cell_i, normal from i to j
  s.bonds = {{0, 1, v(0, 1), v(1, 1), a, {1.0, 0.0}},
             {0, 2, v(1, 1), v(1, 0), a, {0.0, 1.0}},
             {1, 3, v(1, 2), v(1, 1), a, {0.0, 1.0}},
             {2, 3, v(1, 1), v(2, 1), a, {1.0, 0.0}}};
  s.generation.boundary_segments = 4;  // the square is the regular 4-gon of the disk
  s.generation.n_cells = 4;
  s.generation.total_bond_length = 4 * a;
  s.generation.reference_bond_length = 4 * a;
  return s;
}

// Rectangular cells of the given widths side by side along x (height `height`, centred on
// the origin), bonded along their shared vertical edges: bond k joins cells k and k + 1.
inline meshes::Sample strip_sample(const std::vector<double>& widths, double height) {
  meshes::Sample s;
  double total = 0.0;
  for (double w : widths) total += w;
  s.diameter = std::hypot(total, height);  // the strip's corners lie on the circle
  double x = -0.5 * total;
  for (std::size_t k = 0; k <= widths.size(); ++k) {
    s.vertices.push_back({x, -0.5 * height});  // vertex 2k: bottom
    s.vertices.push_back({x, 0.5 * height});   // vertex 2k + 1: top
    if (k < widths.size()) x += widths[k];
  }
  for (int k = 0; k < static_cast<int>(widths.size()); ++k) {
    s.cells.push_back({2 * k, 2 * k + 2, 2 * k + 3, 2 * k + 1});
    if (k > 0) s.bonds.push_back({k - 1, k, 2 * k, 2 * k + 1, height, {1.0, 0.0}});
  }
  s.generation.n_cells = static_cast<int>(widths.size());
  s.generation.total_bond_length = height * static_cast<double>(s.bonds.size());
  s.generation.reference_bond_length = s.generation.total_bond_length;
  return s;
}

}  // namespace cellbreak::testing
