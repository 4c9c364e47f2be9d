// What a simulation's bonds carry and where they are: read-only views of the state between
// two steps, for the test driver (broken bonds, points off stick), the results and the VTK
// frames (bond forces and geometry).
#include <algorithm>
#include <cmath>

#include "cellbreak/dem/simulation.hpp"
#include "cellbreak/meshes/geometry.hpp"

namespace cellbreak::dem {

using meshes::Vec2;

int Simulation::broken_bond_count() const {
  int n = 0;
  for (std::size_t b = 0; b < sample_.bonds.size(); ++b) n += bond_broken(static_cast<int>(b));
  return n;
}

int Simulation::bond_points_off_stick() const {
  int n = 0;
  for (const Interaction& k : records_) {
    n += k.active && k.law != PointLaw::kContact && k.regime != LocalRegime::kStick;
  }
  return n;
}

std::vector<Vec2> Simulation::bond_forces() const {
  std::vector<Vec2> f(sample_.bonds.size());
  const double h = settings_.time_step;
  for (const Interaction& k : records_) {
    if (!k.active) continue;
    int bond = -1;
    if (k.bond_point >= 0) {
      bond = k.bond_point / 2;
    } else if (k.a < bodies_.n_cells && k.b < bodies_.n_cells) {
      // A contact between the cells of a bond that broke at both points: that bond's force.
      const int i = std::min(k.a, k.b), j = std::max(k.a, k.b);
      for (int e = pair_begin_[i]; e < pair_begin_[i + 1] && bond < 0; ++e) {
        if (pair_bonds_[e].j == j) bond = pair_bonds_[e].bond;
      }
      if (bond < 0) continue;
    } else {
      continue;
    }
    // Impulse on b is r; the force on cell i = sample.cell_i.
    const Vec2 r{(k.r_n * k.nx - k.r_t * k.ny) / h, (k.r_n * k.ny + k.r_t * k.nx) / h};
    const double sign = k.a == sample_.bonds[bond].cell_i ? -1.0 : 1.0;
    f[bond] = f[bond] + sign * r;
  }
  return f;
}

void Simulation::bond_geometry(int bond, Vec2& p0, Vec2& p1, Vec2& normal) const {
  const meshes::Bond& b = sample_.bonds[bond];
  const int i = b.cell_i;
  const double c = std::cos(bodies_.angle[i]), s = std::sin(bodies_.angle[i]);
  p0 = to_world(bodies_.x[i], bodies_.y[i], c, s, points_[2 * bond].local_i);
  p1 = to_world(bodies_.x[i], bodies_.y[i], c, s, points_[2 * bond + 1].local_i);
  normal = rotate_to_world(c, s, points_[2 * bond].normal_i);
}

}  // namespace cellbreak::dem
