#include "frame.hpp"

#include "cellbreak/meshes/bond_force.hpp"

namespace cellbreak::dem {

Frame make_frame(const Simulation& sim, const StepReport& report, double load, double displacement,
                 const std::vector<int>& fragment_of_cell) {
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
    bf.w = 0.5 * (p0.w_n + p0.w_t + p1.w_n + p1.w_t);
    // Simulation::bond_forces gives the force on cell i; the outputs carry the one on j.
    bf.force = meshes::Vec2{-forces[k].x, -forces[k].y};
    sim.bond_geometry(static_cast<int>(k), bf.p0, bf.p1, bf.normal);
    const meshes::BondForceComponents c = meshes::bond_force_components(bf.force, bf.normal);
    bf.f_n = c.f_n;
    bf.f_t = c.f_t;
  }
  f.fragment = fragment_of_cell;
  return f;
}

}  // namespace cellbreak::dem
