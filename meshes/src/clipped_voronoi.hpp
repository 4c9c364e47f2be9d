// Centroidal Voronoi tessellation of a stretched regular polygon (private to meshes/).
//
// The domain of the Lloyd iterations is the regular `segments`-gon of circumradius R
// stretched by s in x (so that x -> x/s gives back the regular polygon: docs/meshes.md,
// Generation 2). Voronoi cells come from a CGAL Delaunay triangulation (exact predicates)
// of the seeds plus a ring of far "ghost" seeds that bound every real cell without
// owning any point of the domain; each cell is clipped against the domain's sides.
// Every vertex of the clipped tessellation is named symbolically (a Delaunay face, a
// corner, or a Voronoi edge crossing a side) and computed once from that name, so
// neighbouring cells share bit-identical vertices by construction.
#pragma once

#include <vector>

#include "cellbreak/meshes/sample.hpp"

namespace cellbreak::meshes::detail {

// Corner k sits at angle 2 pi k / segments; corners are counter-clockwise.
struct StretchedPolygon {
  double radius = 1.0;
  double stretch = 1.0;
  int segments = 128;
  std::vector<Vec2> corners;       // stretched frame: (s R cos a_k, R sin a_k)
  std::vector<Vec2> unit_corners;  // regular polygon: (R cos a_k, R sin a_k)
};

StretchedPolygon make_stretched_polygon(double radius, double stretch, int segments);

// True when p (unstretched frame) lies strictly inside every side of the regular polygon.
bool strictly_inside_unit_polygon(const StretchedPolygon& polygon, Vec2 p);

enum class VertexKind { interior, boundary, corner };

// A tiling of the regular polygon (unstretched frame) by convex cells indexing one vertex
// list. `segment` is the polygon side a boundary vertex lies on, or the corner's index
// (a corner k lies on sides k - 1 and k); -1 for interior vertices.
struct Tessellation {
  int segments = 0;
  std::vector<Vec2> vertices;
  std::vector<VertexKind> kinds;
  std::vector<int> segment;
  std::vector<std::vector<int>> cells;
};

// `iterations` Lloyd steps (seed -> centroid of its clipped cell), stretched frame.
std::vector<Vec2> lloyd_relaxation(std::vector<Vec2> seeds, const StretchedPolygon& polygon,
                                   int iterations);

// The clipped Voronoi cells of `seeds` (stretched frame), mapped to the unstretched
// frame; cell c belongs to seed c.
Tessellation clipped_voronoi_tessellation(const std::vector<Vec2>& seeds,
                                          const StretchedPolygon& polygon);

}  // namespace cellbreak::meshes::detail
