#include "cellbreak/dem/frame.hpp"

#include <numeric>

#include "cellbreak/meshes/geometry.hpp"

namespace cellbreak::dem {

namespace {

int find_root(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

}  // namespace

Frame make_frame(const Simulation& sim, const StepReport& report, double load,
                 double displacement) {
  const Bodies& b = sim.bodies();
  const meshes::Sample& sample = sim.sample();
  Frame f;
  f.step = sim.steps_done() - 1;
  f.time = sim.time();
  f.load = load;
  f.displacement = displacement;
  f.bottom_force = report.bottom_force;
  f.top_force = report.top_force;
  const auto n = static_cast<std::size_t>(b.n_cells);
  f.x.assign(b.x.begin(), b.x.begin() + n);
  f.y.assign(b.y.begin(), b.y.begin() + n);
  f.angle.assign(b.angle.begin(), b.angle.begin() + n);
  f.vx.assign(b.vx.begin(), b.vx.begin() + n);
  f.vy.assign(b.vy.begin(), b.vy.begin() + n);
  f.omega.assign(b.omega.begin(), b.omega.begin() + n);
  f.energies = sim.energies();

  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  const std::vector<meshes::Vec2> forces = sim.bond_forces();
  const auto& points = sim.bond_points();
  f.bonds.resize(sample.bonds.size());
  for (std::size_t k = 0; k < sample.bonds.size(); ++k) {
    BondFrame& bf = f.bonds[k];
    const BondPointState& p0 = points[2 * k];
    const BondPointState& p1 = points[2 * k + 1];
    const bool broken = p0.broken && p1.broken;
    if (broken) {
      bf.state = meshes::BondStateKind::kBroken;
      ++f.broken_bonds;
      const BondPointState& last = p0.broke_step >= p1.broke_step ? p0 : p1;
      bf.broke_step = last.broke_step;
      bf.mode = last.mode;
    } else if (p0.broken || p1.broken || p0.yielded || p1.yielded) {
      bf.state = meshes::BondStateKind::kYielding;
    }
    if (!broken) {
      const int ri = find_root(parent, sample.bonds[k].cell_i);
      const int rj = find_root(parent, sample.bonds[k].cell_j);
      parent[std::max(ri, rj)] = std::min(ri, rj);
    }
    bf.w = 0.5 * (p0.w_n + p0.w_t + p1.w_n + p1.w_t);
    bf.force = forces[k];
    sim.bond_geometry(static_cast<int>(k), bf.p0, bf.p1, bf.normal);
    bf.f_n = -meshes::dot(bf.force, bf.normal);
    bf.f_t = -meshes::dot(bf.force, meshes::Vec2{-bf.normal.y, bf.normal.x});
  }
  f.fragment.resize(n);
  for (std::size_t c = 0; c < n; ++c) f.fragment[c] = find_root(parent, static_cast<int>(c));
  return f;
}

}  // namespace cellbreak::dem
