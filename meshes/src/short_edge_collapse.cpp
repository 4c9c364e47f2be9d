#include "short_edge_collapse.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <tuple>
#include <utility>
#include <vector>

#include "cellbreak/meshes/geometry.hpp"

namespace cellbreak::meshes::detail {

namespace {

struct ShortEdge {
  double length = 0.0;
  int a = 0;
  int b = 0;
};

bool is_boundary(VertexKind kind) {
  return kind != VertexKind::interior;
}

// The sides a boundary vertex lies on (a corner lies on two).
std::vector<int> sides_of(const Tessellation& t, int v) {
  const int m = t.segments;
  switch (t.kinds[static_cast<std::size_t>(v)]) {
    case VertexKind::interior:
      return {};
    case VertexKind::boundary:
      return {t.segment[static_cast<std::size_t>(v)]};
    case VertexKind::corner:
      break;
  }
  const int k = t.segment[static_cast<std::size_t>(v)];
  return {(k + m - 1) % m, k};
}

// Where the merged vertex of a and b goes, and what it is; nothing when merging would move
// the boundary polygon.
struct Merge {
  Vec2 position;
  VertexKind kind = VertexKind::interior;
  int segment = -1;
};

std::optional<Merge> merge_of(const Tessellation& t, int a, int b) {
  const auto ua = static_cast<std::size_t>(a);
  const auto ub = static_cast<std::size_t>(b);
  const Vec2 pa = t.vertices[ua];
  const Vec2 pb = t.vertices[ub];
  const bool ba = is_boundary(t.kinds[ua]);
  const bool bb = is_boundary(t.kinds[ub]);
  if (!ba && !bb) return Merge{0.5 * (pa + pb), VertexKind::interior, -1};
  if (ba && !bb) return Merge{pa, t.kinds[ua], t.segment[ua]};
  if (!ba && bb) return Merge{pb, t.kinds[ub], t.segment[ub]};
  // Both on the boundary: only along one side, keeping a corner where it is.
  const std::vector<int> sa = sides_of(t, a);
  const std::vector<int> sb = sides_of(t, b);
  const bool share = std::any_of(
      sa.begin(), sa.end(), [&](int s) { return std::find(sb.begin(), sb.end(), s) != sb.end(); });
  if (!share) return std::nullopt;
  const bool ca = t.kinds[ua] == VertexKind::corner;
  const bool cb = t.kinds[ub] == VertexKind::corner;
  if (ca && cb) return std::nullopt;
  if (ca) return Merge{pa, VertexKind::corner, t.segment[ua]};
  if (cb) return Merge{pb, VertexKind::corner, t.segment[ub]};
  return Merge{0.5 * (pa + pb), VertexKind::boundary, t.segment[ua]};
}

// Cell with b replaced by a and repeated neighbours removed.
std::vector<int> replaced(const std::vector<int>& cell, int a, int b) {
  std::vector<int> out;
  out.reserve(cell.size());
  for (int v : cell) {
    const int w = v == b ? a : v;
    if (out.empty() || out.back() != w) out.push_back(w);
  }
  while (out.size() > 1 && out.front() == out.back()) out.pop_back();
  return out;
}

// Strictly convex and counter-clockwise at every corner between two edges of at least
// `short_length`; corners at edges still to be collapsed are judged after their collapse.
bool convex_apart_from_short_edges(const std::vector<Vec2>& polygon, double short_length) {
  const std::size_t n = polygon.size();
  if (n < 3 || !(signed_area(polygon) > 0.0)) return false;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e1 = polygon[i] - polygon[(i + n - 1) % n];
    const Vec2 e2 = polygon[(i + 1) % n] - polygon[i];
    const double l1 = norm(e1);
    const double l2 = norm(e2);
    if (l1 < short_length || l2 < short_length) continue;
    if (!(cross(e1, e2) > kConvexityMargin * l1 * l2)) return false;
  }
  return true;
}

bool has_edge(const std::vector<int>& cell, int a, int b) {
  for (std::size_t k = 0; k < cell.size(); ++k) {
    const int u = cell[k];
    const int v = cell[(k + 1) % cell.size()];
    if ((u == a && v == b) || (u == b && v == a)) return true;
  }
  return false;
}

// The edges shorter than `fraction` of the mean edge length, shortest first (ties by
// vertex), and that threshold; nothing when the cells have no edge.
std::optional<std::vector<ShortEdge>> short_edges_of(const Tessellation& t, double fraction,
                                                     double& threshold) {
  std::map<std::pair<int, int>, double> edges;
  for (const auto& cell : t.cells) {
    for (std::size_t k = 0; k < cell.size(); ++k) {
      const int u = cell[k];
      const int v = cell[(k + 1) % cell.size()];
      const double length =
          norm(t.vertices[static_cast<std::size_t>(v)] - t.vertices[static_cast<std::size_t>(u)]);
      edges.emplace(std::pair{std::min(u, v), std::max(u, v)}, length);
    }
  }
  threshold = 0.0;
  if (edges.empty()) return std::nullopt;
  double total = 0.0;
  for (const auto& [key, length] : edges) total += length;
  threshold = fraction * total / static_cast<double>(edges.size());
  std::vector<ShortEdge> short_edges;
  for (const auto& [key, length] : edges) {
    if (length < threshold) short_edges.push_back({length, key.first, key.second});
  }
  std::sort(short_edges.begin(), short_edges.end(), [](const ShortEdge& x, const ShortEdge& y) {
    return std::tie(x.length, x.a, x.b) < std::tie(y.length, y.a, y.b);
  });
  return short_edges;
}

// Drops the vertices no cell uses, the others keeping their order.
void renumber_used_vertices(Tessellation& t) {
  std::vector<int> renumber(t.vertices.size(), -1);
  Tessellation compact;
  compact.segments = t.segments;
  std::vector<bool> used(t.vertices.size(), false);
  for (const auto& cell : t.cells) {
    for (int v : cell) used[static_cast<std::size_t>(v)] = true;
  }
  for (std::size_t v = 0; v < t.vertices.size(); ++v) {
    if (!used[v]) continue;
    renumber[v] = static_cast<int>(compact.vertices.size());
    compact.vertices.push_back(t.vertices[v]);
    compact.kinds.push_back(t.kinds[v]);
    compact.segment.push_back(t.segment[v]);
  }
  for (auto& cell : t.cells) {
    for (int& v : cell) v = renumber[static_cast<std::size_t>(v)];
  }
  compact.cells = std::move(t.cells);
  t = std::move(compact);
}

}  // namespace

CollapseReport collapse_short_edges(Tessellation& t, double fraction) {
  CollapseReport report;
  double threshold = 0.0;
  const std::optional<std::vector<ShortEdge>> short_edges = short_edges_of(t, fraction, threshold);
  if (!short_edges) return report;

  std::vector<std::vector<int>> vertex_cells(t.vertices.size());
  for (std::size_t c = 0; c < t.cells.size(); ++c) {
    for (int v : t.cells[c])
      vertex_cells[static_cast<std::size_t>(v)].push_back(static_cast<int>(c));
  }
  std::vector<bool> alive(t.vertices.size(), true);

  std::vector<Vec2> polygon;
  for (const ShortEdge& edge : *short_edges) {
    const int a = edge.a;
    const int b = edge.b;
    const auto ua = static_cast<std::size_t>(a);
    const auto ub = static_cast<std::size_t>(b);
    if (!alive[ua] || !alive[ub]) continue;
    if (!(norm(t.vertices[ub] - t.vertices[ua]) < threshold)) continue;
    std::vector<int> affected = vertex_cells[ua];
    affected.insert(affected.end(), vertex_cells[ub].begin(), vertex_cells[ub].end());
    std::sort(affected.begin(), affected.end());
    affected.erase(std::unique(affected.begin(), affected.end()), affected.end());
    const bool is_edge = std::any_of(affected.begin(), affected.end(), [&](int c) {
      return has_edge(t.cells[static_cast<std::size_t>(c)], a, b);
    });
    if (!is_edge) continue;
    const std::optional<Merge> merge = merge_of(t, a, b);
    if (!merge) {
      ++report.skipped;
      continue;
    }
    // Try the merge on every affected cell before committing it.
    std::vector<std::vector<int>> trial;
    bool acceptable = true;
    for (int c : affected) {
      trial.push_back(replaced(t.cells[static_cast<std::size_t>(c)], a, b));
      polygon.clear();
      for (int v : trial.back()) {
        polygon.push_back(v == a ? merge->position : t.vertices[static_cast<std::size_t>(v)]);
      }
      if (!convex_apart_from_short_edges(polygon, threshold)) {
        acceptable = false;
        break;
      }
    }
    if (!acceptable) {
      ++report.skipped;
      continue;
    }
    for (std::size_t k = 0; k < affected.size(); ++k) {
      t.cells[static_cast<std::size_t>(affected[k])] = std::move(trial[k]);
    }
    t.vertices[ua] = merge->position;
    t.kinds[ua] = merge->kind;
    t.segment[ua] = merge->segment;
    vertex_cells[ua] = std::move(affected);
    vertex_cells[ub].clear();
    alive[ub] = false;
    ++report.collapsed;
  }

  renumber_used_vertices(t);
  return report;
}

}  // namespace cellbreak::meshes::detail
