// Fragments of a sample: the clusters of cells still held together by cohesive bonds
// (intact or yielding), found by union-find over the bond list. Both methods call this
// every step with their per-bond state, so it is O(bonds * alpha(cells)) and allocates
// only in the constructor. A fragment is named by its smallest cell id; its area is the
// sum of its cells' undeformed areas (rigid cells in the DEM; the FEM's small strains do
// not change which side of split_fraction a fragment is on).
#pragma once

#include <vector>

#include "cellbreak/meshes/result.hpp"
#include "cellbreak/meshes/sample.hpp"

namespace cellbreak::meshes {

struct Fragment {
  int id = 0;         // smallest cell id in the fragment
  int cells = 0;      // number of cells
  double area = 0.0;  // m^2
};

// Bond k of the sample's list still holds its two cells together.
inline bool is_cohesive(BondStateKind state) {
  return state != BondStateKind::kBroken;
}

class FragmentFinder {
 public:
  explicit FragmentFinder(const Sample& sample);

  // Recomputes the fragments from cohesive[k] (one flag per bond, sample order).
  // Throws std::invalid_argument when the size does not match the bond list.
  void update(const std::vector<char>& cohesive);

  // After update(): the fragment id (smallest cell id of its cluster) of every cell.
  const std::vector<int>& fragment_of_cell() const { return fragment_of_cell_; }
  // After update(): every fragment, largest area first (ties: smaller id first).
  const std::vector<Fragment>& fragments() const { return fragments_; }
  double total_area() const { return total_area_; }
  // Number of fragments holding at least `fraction` of the total area.
  int fragments_at_least(double fraction) const;

 private:
  int find(int cell);

  std::vector<std::pair<int, int>> bond_cells_;
  std::vector<double> cell_area_;
  double total_area_ = 0.0;
  std::vector<int> parent_;
  std::vector<int> fragment_of_cell_;
  std::vector<int> slot_of_root_;
  std::vector<Fragment> fragments_;
};

}  // namespace cellbreak::meshes
