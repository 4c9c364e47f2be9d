#include "bond_list.hpp"

#include <map>
#include <utility>

#include "cellbreak/meshes/geometry.hpp"

namespace cellbreak::meshes::detail {

std::vector<Bond> build_bond_list(const std::vector<Vec2>& vertices,
                                  const std::vector<std::vector<int>>& cells) {
  std::map<std::pair<int, int>, int> owner;  // directed edge (a, b) -> cell it runs CCW around
  for (std::size_t c = 0; c < cells.size(); ++c) {
    const auto& cell = cells[c];
    for (std::size_t k = 0; k < cell.size(); ++k) {
      owner.emplace(std::pair{cell[k], cell[(k + 1) % cell.size()]}, static_cast<int>(c));
    }
  }
  std::vector<Bond> bonds;
  for (std::size_t c = 0; c < cells.size(); ++c) {
    const auto& cell = cells[c];
    const int i = static_cast<int>(c);
    for (std::size_t k = 0; k < cell.size(); ++k) {
      const int a = cell[k];
      const int b = cell[(k + 1) % cell.size()];
      const auto other = owner.find({b, a});
      if (other == owner.end() || other->second <= i) continue;
      const Vec2 d = vertices[static_cast<std::size_t>(b)] - vertices[static_cast<std::size_t>(a)];
      const double length = norm(d);
      // Outward normal of a counter-clockwise edge: the edge direction turned clockwise.
      bonds.push_back({i, other->second, a, b, length, {d.y / length, -d.x / length}});
    }
  }
  return bonds;
}

}  // namespace cellbreak::meshes::detail
