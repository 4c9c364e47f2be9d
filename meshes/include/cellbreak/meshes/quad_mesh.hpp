// The FEM mesh of a sample (docs/meshes.md, "FEM quad mesh"): each n-gon cell split
// into n quadrilaterals (centroid, edge midpoint, vertex, next edge midpoint), then
// `refine` global bisections of every quad. Vertices are shared inside a cell and
// numbered so that the nodes on both sides of a shared cell edge sit at identical
// positions; every quad carries the id of its cell. No deal.II here: fem/ builds its
// triangulation from this.
#pragma once

#include <array>
#include <vector>

#include "cellbreak/meshes/sample.hpp"

namespace cellbreak::meshes {

struct QuadMesh {
  std::vector<Vec2> vertices;             // per-cell copies: no vertex is shared by two cells
  std::vector<std::array<int, 4>> quads;  // counter-clockwise vertex indices
  std::vector<int> quad_cell;             // cell id of each quad
};

QuadMesh build_quad_mesh(const Sample& sample, int refine = 0);

}  // namespace cellbreak::meshes
