#include "cellbreak/meshes/platen_contact_set.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <tuple>
#include <utility>

#include "cellbreak/meshes/geometry.hpp"

namespace cellbreak::meshes {

std::vector<std::vector<Edge>> boundary_edges_by_cell(const Sample& sample) {
  std::map<std::pair<int, int>, int> bonded;
  for (const Bond& b : sample.bonds) ++bonded[{std::min(b.v0, b.v1), std::max(b.v0, b.v1)}];
  std::vector<std::vector<Edge>> out(sample.cells.size());
  for (std::size_t c = 0; c < sample.cells.size(); ++c) {
    const std::vector<int>& cell = sample.cells[c];
    for (std::size_t k = 0; k < cell.size(); ++k) {
      const int a = cell[k];
      const int b = cell[(k + 1) % cell.size()];
      if (bonded.count({std::min(a, b), std::max(a, b)}) == 0) out[c].push_back({a, b});
    }
  }
  return out;
}

std::vector<PlatenContact> contacts_at_vertices(const Sample& sample,
                                                const std::vector<PlatenPointForce>& points,
                                                double tolerance) {
  const auto edges = boundary_edges_by_cell(sample);
  // (bottom first, cell, vertex) -> force
  std::map<std::tuple<int, int, int>, Vec2> summed;
  auto add = [&](const PlatenPointForce& p, int vertex, double share) {
    Vec2& f = summed[{p.platen == Platen::kBottom ? 0 : 1, p.cell, vertex}];
    f = f + share * p.force;
  };
  for (const PlatenPointForce& p : points) {
    const auto& list = edges.at(static_cast<std::size_t>(p.cell));
    double best = std::numeric_limits<double>::infinity();
    Edge on{};
    double s_on = 0.0;
    for (const Edge& e : list) {
      const Vec2 a = sample.vertices[static_cast<std::size_t>(e.v0)];
      const Vec2 b = sample.vertices[static_cast<std::size_t>(e.v1)];
      const Vec2 ab = b - a;
      const double s = std::clamp(dot(p.position - a, ab) / dot(ab, ab), 0.0, 1.0);
      const double distance = norm(p.position - (a + s * ab));
      if (distance < best) {
        best = distance;
        on = e;
        s_on = s;
      }
    }
    if (!(best <= tolerance)) {
      throw std::runtime_error("a platen contact point of cell " + std::to_string(p.cell) +
                               " is not on the cell's boundary");
    }
    const double length = norm(sample.vertices[static_cast<std::size_t>(on.v1)] -
                               sample.vertices[static_cast<std::size_t>(on.v0)]);
    // At a vertex (within the tolerance) the point is that vertex's; inside, the lever rule.
    if (s_on * length <= tolerance) {
      add(p, on.v0, 1.0);
    } else if ((1.0 - s_on) * length <= tolerance) {
      add(p, on.v1, 1.0);
    } else {
      add(p, on.v0, 1.0 - s_on);
      add(p, on.v1, s_on);
    }
  }
  std::vector<PlatenContact> out;
  for (const auto& [key, force] : summed) {
    PlatenContact c;
    c.platen = std::get<0>(key) == 0 ? Platen::kBottom : Platen::kTop;
    c.cell = std::get<1>(key);
    c.vertex = std::get<2>(key);
    c.position = sample.vertices[static_cast<std::size_t>(c.vertex)];
    c.force = force;
    out.push_back(c);
  }
  return out;
}

}  // namespace cellbreak::meshes
