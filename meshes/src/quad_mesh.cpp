#include "cellbreak/meshes/quad_mesh.hpp"

#include <algorithm>
#include <map>
#include <string>
#include <utility>

#include "cellbreak/meshes/error.hpp"
#include "cellbreak/meshes/geometry.hpp"

namespace cellbreak::meshes {

namespace {

// Midpoints are always 0.5 * (a + b): addition commutes exactly in IEEE arithmetic, so
// the two cells along a shared edge compute the same bits whichever way they run it.
Vec2 midpoint(Vec2 a, Vec2 b) {
  return 0.5 * (a + b);
}

// The quads of one cell, with nodes local to the cell.
struct CellMesh {
  std::vector<Vec2> nodes;
  std::vector<std::array<int, 4>> quads;
};

CellMesh split_cell(const std::vector<Vec2>& polygon) {
  const int n = static_cast<int>(polygon.size());
  CellMesh mesh;
  // Nodes: the n vertices, the n edge midpoints (edge k runs from vertex k to k + 1), the
  // centroid.
  mesh.nodes = polygon;
  for (int k = 0; k < n; ++k) mesh.nodes.push_back(midpoint(polygon[k], polygon[(k + 1) % n]));
  mesh.nodes.push_back(centroid(polygon));
  const int centre = 2 * n;
  for (int k = 0; k < n; ++k) {
    const int before = n + (k + n - 1) % n;  // midpoint of the edge ending at vertex k
    const int after = n + k;                 // midpoint of the edge starting at vertex k
    mesh.quads.push_back({centre, before, k, after});
  }
  return mesh;
}

// One global bisection: every quad into four, edge midpoints shared inside the cell.
void refine_once(CellMesh& mesh) {
  std::map<std::pair<int, int>, int> edge_nodes;
  const auto edge_node = [&](int a, int b) {
    const std::pair<int, int> key{std::min(a, b), std::max(a, b)};
    const auto found = edge_nodes.find(key);
    if (found != edge_nodes.end()) return found->second;
    const int id = static_cast<int>(mesh.nodes.size());
    mesh.nodes.push_back(
        midpoint(mesh.nodes[static_cast<std::size_t>(a)], mesh.nodes[static_cast<std::size_t>(b)]));
    edge_nodes.emplace(key, id);
    return id;
  };
  std::vector<std::array<int, 4>> refined;
  refined.reserve(4 * mesh.quads.size());
  for (const auto& q : mesh.quads) {
    const int m01 = edge_node(q[0], q[1]);
    const int m12 = edge_node(q[1], q[2]);
    const int m23 = edge_node(q[2], q[3]);
    const int m30 = edge_node(q[3], q[0]);
    Vec2 sum;
    for (int v : q) sum = sum + mesh.nodes[static_cast<std::size_t>(v)];
    const int centre = static_cast<int>(mesh.nodes.size());
    mesh.nodes.push_back(0.25 * sum);  // the bilinear centre of the quad
    refined.push_back({q[0], m01, centre, m30});
    refined.push_back({m01, q[1], m12, centre});
    refined.push_back({centre, m12, q[2], m23});
    refined.push_back({m30, centre, m23, q[3]});
  }
  mesh.quads = std::move(refined);
}

}  // namespace

QuadMesh build_quad_mesh(const Sample& sample, int refine) {
  if (refine < 0) throw InputError("quad mesh: refine must be >= 0, got " + std::to_string(refine));
  QuadMesh mesh;
  for (std::size_t c = 0; c < sample.cells.size(); ++c) {
    CellMesh cell = split_cell(cell_polygon(sample, static_cast<int>(c)));
    for (int r = 0; r < refine; ++r) refine_once(cell);
    const int offset = static_cast<int>(mesh.vertices.size());
    mesh.vertices.insert(mesh.vertices.end(), cell.nodes.begin(), cell.nodes.end());
    for (auto q : cell.quads) {
      for (int& v : q) v += offset;
      mesh.quads.push_back(q);
      mesh.quad_cell.push_back(static_cast<int>(c));
    }
  }
  return mesh;
}

}  // namespace cellbreak::meshes
