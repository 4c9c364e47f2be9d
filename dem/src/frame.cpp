#include "frame.hpp"

#include <algorithm>

#include "cellbreak/meshes/bond_force.hpp"

namespace cellbreak::dem {

std::vector<meshes::PlatenContact> platen_contacts(const Simulation& sim) {
  const Bodies& b = sim.bodies();
  const double h = sim.settings().time_step;
  std::vector<meshes::PlatenContact> out;
  for (const meshes::Platen platen : {meshes::Platen::kBottom, meshes::Platen::kTop}) {
    const bool bottom = platen == meshes::Platen::kBottom;
    const int platen_body = bottom ? b.bottom_platen() : b.top_platen();
    for (const Interaction& k : sim.interactions()) {
      if (k.law != PointLaw::kContact || !k.active) continue;
      if ((bottom ? k.a : k.b) != platen_body) continue;
      const int cell = bottom ? k.b : k.a;
      const int local = bottom ? k.feature_b : k.feature_a;
      // The impulse acts on b along n and t = (-n_y, n_x); a cell on the top platen is a.
      const double sign = bottom ? 1.0 : -1.0;
      meshes::PlatenContact c;
      c.platen = platen;
      c.cell = cell;
      c.vertex = b.vertex_id[static_cast<std::size_t>(b.vertex_begin[cell] + local)];
      c.position = {k.px, k.py};
      c.force = {sign * (k.r_n * k.nx - k.r_t * k.ny) / h,
                 sign * (k.r_n * k.ny + k.r_t * k.nx) / h};
      out.push_back(c);
    }
  }
  // The records come in sweep order; the file lists them in a fixed order of their own.
  std::sort(out.begin(), out.end(),
            [](const meshes::PlatenContact& p, const meshes::PlatenContact& q) {
              if (p.platen != q.platen) return p.platen == meshes::Platen::kBottom;
              if (p.cell != q.cell) return p.cell < q.cell;
              return p.vertex < q.vertex;
            });
  return out;
}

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
  f.platen_contacts = platen_contacts(sim);
  return f;
}

}  // namespace cellbreak::dem
