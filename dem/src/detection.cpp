#include "cellbreak/dem/detection.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include "cellbreak/meshes/geometry.hpp"

namespace cellbreak::dem {

using meshes::Vec2;

namespace {

Vec2 edge_normal(Vec2 p, Vec2 q) {
  const Vec2 d = q - p;
  const double l = std::hypot(d.x, d.y);
  return {d.y / l, -d.x / l};  // outward for a counter-clockwise polygon
}

struct Separation {
  double distance = -std::numeric_limits<double>::infinity();
  int edge = 0;
};

// Largest separation of `other` from the edges of `poly` (SAT over poly's normals).
Separation max_separation(std::span<const Vec2> poly, std::span<const Vec2> other) {
  Separation best;
  const std::size_t n = poly.size();
  for (std::size_t e = 0; e < n; ++e) {
    const Vec2 p = poly[e];
    const Vec2 nrm = edge_normal(p, poly[(e + 1) % n]);
    double s = std::numeric_limits<double>::infinity();
    for (const Vec2 q : other) s = std::min(s, meshes::dot(nrm, q - p));
    if (s > best.distance) best = {s, static_cast<int>(e)};
  }
  return best;
}

}  // namespace

void collide_polygons(std::span<const Vec2> pa, int index_a, std::span<const Vec2> pb, int index_b,
                      double alert, double parallel_sine, std::vector<ContactPoint>& out) {
  const Separation sa = max_separation(pa, pb);
  if (sa.distance > alert) return;
  const Separation sb = max_separation(pb, pa);
  if (sb.distance > alert) return;
  // Reference polygon: the one with the larger separation; ties go to a (deterministic).
  const double slack = 1e-9 * alert;
  const bool ref_is_a = sa.distance >= sb.distance - slack;
  const std::span<const Vec2> ref = ref_is_a ? pa : pb;
  const std::span<const Vec2> inc = ref_is_a ? pb : pa;
  const int ref_body = ref_is_a ? index_a : index_b;
  const int inc_body = ref_is_a ? index_b : index_a;
  const int e = ref_is_a ? sa.edge : sb.edge;
  const Vec2 v1 = ref[e];
  const Vec2 v2 = ref[(e + 1) % ref.size()];
  const Vec2 nrm = edge_normal(v1, v2);
  const Vec2 tan{-nrm.y, nrm.x};
  const double length = meshes::dot(tan, v2 - v1);

  // Incident edge: the most anti-parallel one.
  const std::size_t m = inc.size();
  std::size_t ie = 0;
  double most = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < m; ++k) {
    const double d = meshes::dot(edge_normal(inc[k], inc[(k + 1) % m]), nrm);
    if (d < most) {
      most = d;
      ie = k;
    }
  }
  const Vec2 q[2] = {inc[ie], inc[(ie + 1) % m]};
  const Vec2 dq = q[1] - q[0];
  const double inc_length = std::hypot(dq.x, dq.y);
  const bool parallel = std::abs(meshes::cross(tan, dq)) <= parallel_sine * inc_length;
  const double s0 = meshes::dot(tan, q[0] - v1);
  const double s1 = meshes::dot(tan, q[1] - v1);
  for (int end = 0; end < 2; ++end) {
    const double s = end == 0 ? s0 : s1;
    Vec2 point = q[end];
    if (s < 0.0 || s > length) {
      // Outside the reference edge: only an edge-edge contact keeps the clipped point;
      // otherwise this is a vertex-vertex configuration, discarded.
      if (!parallel || s1 == s0) continue;
      const double bound = s < 0.0 ? 0.0 : length;
      const double f = (bound - s0) / (s1 - s0);
      if (f < 0.0 || f > 1.0) continue;
      point = q[0] + f * dq;
    }
    const double gap = meshes::dot(nrm, point - v1);
    if (gap > alert) continue;
    ContactPoint c;
    c.a = ref_body;
    c.b = inc_body;
    c.feature_a = e;
    c.feature_b = 2 * static_cast<int>(ie) + end;
    c.point = point - (0.5 * gap) * nrm;  // midway between the two surfaces
    c.normal = nrm;
    c.gap = gap;
    out.push_back(c);
  }
}

namespace {

std::span<const Vec2> cell_of(const DetectionInput& in, int c) {
  return in.vertices.subspan(in.vertex_begin[c], in.vertex_begin[c + 1] - in.vertex_begin[c]);
}

// Platens: each vertex within the alert distance is one point.
void platen_contacts(const DetectionInput& in, std::vector<ContactPoint>& out) {
  for (int pass = 0; pass < 2; ++pass) {
    if (pass == 0 && !in.bottom_platen) continue;
    if (pass == 1 && !in.top_platen) continue;
    for (int c = 0; c < in.n_cells; ++c) {
      const auto poly = cell_of(in, c);
      for (std::size_t k = 0; k < poly.size(); ++k) {
        const double gap = pass == 0 ? poly[k].y - in.bottom_y : in.top_y - poly[k].y;
        if (gap > in.alert) continue;
        ContactPoint p;
        p.a = pass == 0 ? in.bottom_body : c;
        p.b = pass == 0 ? c : in.top_body;
        p.feature_a = pass == 0 ? 0 : static_cast<int>(k);
        p.feature_b = pass == 0 ? static_cast<int>(k) : 0;
        p.point = {poly[k].x, pass == 0 ? poly[k].y - 0.5 * gap : poly[k].y + 0.5 * gap};
        p.normal = {0.0, 1.0};
        p.gap = gap;
        out.push_back(p);
      }
    }
  }
}

// The grid of the broad phase: its spacing (the largest box side) and the range of the boxes'
// lower corners.
struct Grid {
  double spacing = 0.0;
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0;
  double x1 = -x0, y1 = -x0;
};

// The cells' boxes grown by half the alert distance (w.boxes; w.finite: the cell's position is
// finite) and the grid they are filed in.
Grid grow_boxes(const DetectionInput& in, DetectionScratch& w) {
  using Box = DetectionScratch::Box;
  const int n = in.n_cells;
  std::vector<Box>& boxes = w.boxes;
  boxes.resize(static_cast<std::size_t>(n));
  Grid g;
  std::vector<char>& finite = w.finite;
  finite.assign(static_cast<std::size_t>(n), 0);
  for (int c = 0; c < n; ++c) {
    Box b{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
          std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    for (const Vec2 v : cell_of(in, c)) {
      b.x0 = std::min(b.x0, v.x);
      b.x1 = std::max(b.x1, v.x);
      b.y0 = std::min(b.y0, v.y);
      b.y1 = std::max(b.y1, v.y);
    }
    const double h = 0.5 * in.alert;
    boxes[c] = {b.x0 - h, b.x1 + h, b.y0 - h, b.y1 + h};
    // A non-finite position pairs with nothing; the step's own check then stops the run.
    if (!std::isfinite(b.x0 + b.x1 + b.y0 + b.y1)) continue;
    finite[c] = 1;
    g.spacing = std::max({g.spacing, boxes[c].x1 - boxes[c].x0, boxes[c].y1 - boxes[c].y0});
    g.x0 = std::min(g.x0, boxes[c].x0);
    g.y0 = std::min(g.y0, boxes[c].y0);
    g.x1 = std::max(g.x1, boxes[c].x0);
    g.y1 = std::max(g.y1, boxes[c].y0);
  }
  // Any spacing at least the largest side keeps the test exact; a coarser one keeps the grid
  // within 4 N + 16 cells when fragments have flown far apart.
  const double width = g.x1 - g.x0, height = g.y1 - g.y0;
  const double cells_allowed = 4.0 * n + 16.0;
  if (g.spacing > 0.0 && (width / g.spacing + 1.0) * (height / g.spacing + 1.0) > cells_allowed) {
    g.spacing =
        std::max(g.spacing, std::sqrt(width * height / cells_allowed) + 1e-9 * (width + height));
    while ((width / g.spacing + 1.0) * (height / g.spacing + 1.0) > cells_allowed) g.spacing *= 2.0;
  }
  return g;
}

// Broad phase on the grown boxes (w.pairs, unordered): each box is filed under the grid cell of
// its lower corner. Two boxes that overlap then have lower corners at most one grid cell apart
// along each axis, so each box is tested against the 3 x 3 cells around its own: O(N) tests,
// where a sweep along x tests a whole column of the disk per box, O(N^1.5) (docs/dem.md,
// "Detection").
void overlapping_boxes(int n, const Grid& g, DetectionScratch& w) {
  using Box = DetectionScratch::Box;
  const std::vector<Box>& boxes = w.boxes;
  const std::vector<char>& finite = w.finite;
  std::vector<std::pair<int, int>>& pairs = w.pairs;
  pairs.clear();
  if (!(g.spacing > 0.0)) return;
  const double spacing = g.spacing;
  const int columns = static_cast<int>((g.x1 - g.x0) / spacing) + 1;
  const int rows = static_cast<int>((g.y1 - g.y0) / spacing) + 1;
  const auto grid_column = [&](int c) { return static_cast<int>((boxes[c].x0 - g.x0) / spacing); };
  const auto grid_row = [&](int c) { return static_cast<int>((boxes[c].y0 - g.y0) / spacing); };
  // Counting sort by grid cell (row-major; by index within a cell).
  std::vector<int>& start = w.start;
  start.assign(static_cast<std::size_t>(columns) * rows + 1, 0);
  for (int c = 0; c < n; ++c) {
    if (finite[c]) ++start[grid_row(c) * columns + grid_column(c) + 1];
  }
  for (std::size_t k = 1; k < start.size(); ++k) start[k] += start[k - 1];
  std::vector<int>& filed = w.filed;
  filed.resize(static_cast<std::size_t>(start.back()));
  std::vector<int>& next = w.next;
  next.assign(start.begin(), start.end() - 1);
  for (int c = 0; c < n; ++c) {
    if (finite[c]) filed[next[grid_row(c) * columns + grid_column(c)]++] = c;
  }
  // The boxes in filing order, so that a grid cell's boxes lie side by side; the cells' own
  // order is random in space, and at N0 = 6 400 every box test waited for a cache line
  // (docs/dem.md, "Detection").
  std::vector<Box>& filed_boxes = w.filed_boxes;
  filed_boxes.resize(filed.size());
  for (std::size_t k = 0; k < filed.size(); ++k) filed_boxes[k] = boxes[filed[k]];
  const auto test = [&](int k, int m) {
    const Box& p = filed_boxes[k];
    const Box& q = filed_boxes[m];
    if (q.x0 > p.x1 || p.x0 > q.x1 || q.y0 > p.y1 || p.y0 > q.y1) return;
    pairs.emplace_back(std::min(filed[k], filed[m]), std::max(filed[k], filed[m]));
  };
  // Each pair of boxes in neighbouring grid cells is tested once: within a grid cell, and
  // against the forward half of the 3 x 3 stencil (east, and the three cells of the row above).
  for (int j = 0; j < rows; ++j) {
    for (int i = 0; i < columns; ++i) {
      const int own_begin = start[j * columns + i], own_end = start[j * columns + i + 1];
      const int east_end = i + 1 < columns ? start[j * columns + i + 2] : own_end;
      int m0 = 0, m1 = 0;
      if (j + 1 < rows) {
        const int above = (j + 1) * columns;
        m0 = start[above + std::max(i - 1, 0)];
        m1 = start[above + std::min(i + 1, columns - 1) + 1];
      }
      for (int k = own_begin; k < own_end; ++k) {
        for (int m = k + 1; m < east_end; ++m) test(k, m);
        for (int m = m0; m < m1; ++m) test(k, m);
      }
    }
  }
}

// w.pairs into w.sorted in (lower, upper) order: a counting sort on the lower index, then each
// group (a few entries) sorted by the upper one.
void sort_pairs(int n, DetectionScratch& w) {
  std::vector<int>& group = w.group;
  group.assign(static_cast<std::size_t>(n) + 1, 0);
  for (const auto& pair : w.pairs) ++group[pair.first + 1];
  for (std::size_t k = 1; k < group.size(); ++k) group[k] += group[k - 1];
  std::vector<std::pair<int, int>>& sorted = w.sorted;
  sorted.resize(w.pairs.size());
  w.fill.assign(group.begin(), group.end() - 1);
  for (const auto& pair : w.pairs) sorted[w.fill[pair.first]++] = pair;
  for (int a = 0; a < n; ++a) {
    std::sort(sorted.begin() + group[a], sorted.begin() + group[a + 1]);
  }
}

}  // namespace

void detect_contacts(const DetectionInput& in, const std::function<bool(int, int)>& skip_pair,
                     std::vector<ContactPoint>& out, DetectionScratch* scratch) {
  out.clear();
  std::optional<DetectionScratch> own_scratch;
  DetectionScratch& w = scratch != nullptr ? *scratch : own_scratch.emplace();
  platen_contacts(in, out);
  overlapping_boxes(in.n_cells, grow_boxes(in, w), w);
  sort_pairs(in.n_cells, w);
  for (const auto& [i, j] : w.sorted) {
    if (skip_pair(i, j)) continue;
    collide_polygons(cell_of(in, i), i, cell_of(in, j), j, in.alert, in.parallel_sine, out);
  }
}

}  // namespace cellbreak::dem
