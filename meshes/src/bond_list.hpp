// The bond list of a tiling (private to meshes/; docs/meshes.md, Generation 7): one bond per
// edge shared by two cells, cell_i < cell_j, v0 -> v1 counter-clockwise around cell_i,
// its length and the unit normal from cell_i to cell_j. Boundary edges carry none.
// Bonds come in the order of cell_i, then of the edges of cell_i.
#pragma once

#include <vector>

#include "cellbreak/meshes/sample.hpp"

namespace cellbreak::meshes::detail {

std::vector<Bond> build_bond_list(const std::vector<Vec2>& vertices,
                                  const std::vector<std::vector<int>>& cells);

}  // namespace cellbreak::meshes::detail
