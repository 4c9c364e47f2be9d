#include "cellbreak/meshes/fragments.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <tuple>

#include "cellbreak/meshes/geometry.hpp"

namespace cellbreak::meshes {

FragmentFinder::FragmentFinder(const Sample& sample) {
  const int n = static_cast<int>(sample.cells.size());
  cell_area_.resize(static_cast<std::size_t>(n));
  for (int c = 0; c < n; ++c) {
    cell_area_[static_cast<std::size_t>(c)] = signed_area(cell_polygon(sample, c));
    total_area_ += cell_area_[static_cast<std::size_t>(c)];
  }
  bond_cells_.reserve(sample.bonds.size());
  for (const Bond& b : sample.bonds) bond_cells_.emplace_back(b.cell_i, b.cell_j);
  parent_.resize(static_cast<std::size_t>(n));
  fragment_of_cell_.resize(static_cast<std::size_t>(n));
  slot_of_root_.resize(static_cast<std::size_t>(n));
  fragments_.reserve(static_cast<std::size_t>(n));
  update(std::vector<char>(bond_cells_.size(), 1));
}

int FragmentFinder::find(int cell) {
  auto& p = parent_;
  while (p[static_cast<std::size_t>(cell)] != cell) {
    // Path halving keeps the trees flat without recursion.
    p[static_cast<std::size_t>(cell)] =
        p[static_cast<std::size_t>(p[static_cast<std::size_t>(cell)])];
    cell = p[static_cast<std::size_t>(cell)];
  }
  return cell;
}

void FragmentFinder::update(const std::vector<char>& cohesive) {
  if (cohesive.size() != bond_cells_.size()) {
    throw std::invalid_argument("FragmentFinder::update: one flag per bond expected");
  }
  std::iota(parent_.begin(), parent_.end(), 0);
  for (std::size_t k = 0; k < bond_cells_.size(); ++k) {
    if (!cohesive[k]) continue;
    const int ri = find(bond_cells_[k].first);
    const int rj = find(bond_cells_[k].second);
    // The smaller root wins, so a fragment's root is its smallest cell id.
    if (ri != rj) parent_[static_cast<std::size_t>(std::max(ri, rj))] = std::min(ri, rj);
  }
  fragments_.clear();
  const int n = static_cast<int>(parent_.size());
  for (int c = 0; c < n; ++c) {
    const int root = find(c);
    fragment_of_cell_[static_cast<std::size_t>(c)] = root;
    if (root == c) {
      slot_of_root_[static_cast<std::size_t>(c)] = static_cast<int>(fragments_.size());
      fragments_.push_back({c, 0, 0.0});
    }
    Fragment& f =
        fragments_[static_cast<std::size_t>(slot_of_root_[static_cast<std::size_t>(root)])];
    ++f.cells;
    f.area += cell_area_[static_cast<std::size_t>(c)];
  }
  std::sort(fragments_.begin(), fragments_.end(), [](const Fragment& a, const Fragment& b) {
    return std::tie(b.area, a.id) < std::tie(a.area, b.id);
  });
}

int FragmentFinder::fragments_at_least(double fraction) const {
  int count = 0;
  for (const Fragment& f : fragments_) {
    if (f.area >= fraction * total_area_) ++count;
  }
  return count;
}

}  // namespace cellbreak::meshes
