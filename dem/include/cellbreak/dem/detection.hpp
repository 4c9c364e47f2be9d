// Contact detection for what is not a bond: a uniform-grid broad phase on the cells'
// bounding boxes, a polygon-polygon narrow phase by reference-edge clipping (vertex-edge:
// one point; edge-edge: two points; vertex-vertex discarded, paper 2.2), and the
// polygon-platen contacts (every cell vertex within the alert distance of a platen line).
// Pairs that still hold a live bond point are skipped: bonds come from the sample only.
// The output order is deterministic (sorted pairs, fixed feature order).
#pragma once

#include <functional>
#include <span>
#include <utility>
#include <vector>

#include "cellbreak/meshes/sample.hpp"

namespace cellbreak::dem {

// One detected contact point: n from body a to body b, gap along n (negative: overlap).
// The features (reference edge of a, incident edge end of b, or the platen vertex) key
// the warm start from one step to the next.
struct ContactPoint {
  int a = 0;
  int b = 0;
  int feature_a = 0;
  int feature_b = 0;
  meshes::Vec2 point;
  meshes::Vec2 normal;
  double gap = 0.0;
};

// Narrow phase of two convex counter-clockwise polygons. Appends 0, 1 or 2 points to
// `out` (bodies a = index_a or index_b depending on which edge is the reference).
// `parallel_sine`: incident and reference edges whose directions differ by less than this
// (sine of the angle) make an edge-edge contact.
void collide_polygons(std::span<const meshes::Vec2> pa, int index_a,
                      std::span<const meshes::Vec2> pb, int index_b, double alert,
                      double parallel_sine, std::vector<ContactPoint>& out);

struct DetectionInput {
  std::span<const meshes::Vec2> vertices;  // world vertices of all cells
  std::span<const int> vertex_begin;       // cell c: vertices[begin[c] .. begin[c+1])
  int n_cells = 0;
  int bottom_body = 0;
  int top_body = 0;
  double bottom_y = 0.0;
  double top_y = 0.0;
  bool bottom_platen = true;
  bool top_platen = true;
  double alert = 0.0;
  double parallel_sine = 1e-2;
};

// Reusable storage of detect_contacts (the broad phase's boxes, grid and pairs), so that a
// step allocates nothing once warm.
struct DetectionScratch {
  struct Box {
    double x0, x1, y0, y1;
  };
  std::vector<Box> boxes, filed_boxes;
  std::vector<char> finite;
  std::vector<int> start, filed, next, group, fill;
  std::vector<std::pair<int, int>> pairs, sorted;
};

// All contacts; `skip_pair(i, j)` (i < j) says a live bond holds the pair. Platen
// contacts first (bottom, then top, by cell), then cell pairs in (i, j) order. `scratch`
// may be null (then the call uses storage of its own).
void detect_contacts(const DetectionInput& input, const std::function<bool(int, int)>& skip_pair,
                     std::vector<ContactPoint>& out, DetectionScratch* scratch = nullptr);

}  // namespace cellbreak::dem
