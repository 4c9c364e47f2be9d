// Short-edge collapse of a tessellation (private to meshes/; docs/meshes.md, Generation 5).
//
// Voronoi vertices of nearly co-circular seeds, and Voronoi edges that graze the boundary,
// leave edges far shorter than the cell size. Each edge shorter than `fraction` of the mean
// edge length is merged into one vertex (shortest first): at the midpoint of two interior
// vertices, at the boundary vertex when one is on the boundary, at the corner (or the
// midpoint) when both lie on the same side, so the boundary polygon is kept. A collapse that
// would leave a cell not strictly convex (with a relative margin of 1e-9) or with fewer than
// three vertices is skipped. Unused vertices are removed at the end, order kept.
#pragma once

#include "clipped_voronoi.hpp"

namespace cellbreak::meshes::detail {

struct CollapseReport {
  int collapsed = 0;
  int skipped = 0;  // short edges left because collapsing them would break convexity
};

CollapseReport collapse_short_edges(Tessellation& tessellation, double fraction);

// The margin used for convexity here and in the generator's final check.
inline constexpr double kConvexityMargin = 1e-9;

}  // namespace cellbreak::meshes::detail
