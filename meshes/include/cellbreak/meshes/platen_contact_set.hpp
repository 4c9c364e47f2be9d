// The platen contact set of a run in the terms of the sample (result.json's platen_contacts,
// docs/file-formats.md): the boundary edges of each cell, and the mapping of contact points
// that lie on them (a FEM boundary node, a DEM vertex) to the sample vertices they sit at. A
// point inside a boundary edge is given to the edge's two end vertices by the lever rule, which
// keeps the force and its moment; for rigid cells that is the same set of admissible forces.
#pragma once

#include <vector>

#include "cellbreak/meshes/result.hpp"
#include "cellbreak/meshes/sample.hpp"

namespace cellbreak::meshes {

struct Edge {
  int v0 = 0;
  int v1 = 0;  // counter-clockwise around the cell
};

// Per cell, the edges no bond covers (on the disk's boundary), in the cell's vertex order.
std::vector<std::vector<Edge>> boundary_edges_by_cell(const Sample& sample);

// A platen pushing a cell at a point of its boundary (reference coordinates).
struct PlatenPointForce {
  Platen platen = Platen::kBottom;
  int cell = 0;
  Vec2 position;
  Vec2 force;  // on the cell, N
};

// The points as contacts at sample vertices, summed per (platen, cell, vertex), bottom first,
// then by cell and vertex; `position` is the vertex's. A point farther than `tolerance` (m) from
// every boundary edge of its cell throws std::runtime_error (a solver's inconsistency, not input).
std::vector<PlatenContact> contacts_at_vertices(const Sample& sample,
                                                const std::vector<PlatenPointForce>& points,
                                                double tolerance);

}  // namespace cellbreak::meshes
