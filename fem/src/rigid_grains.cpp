// The rigid-motion map of every grain and the projections through it.
#include "rigid_grains.hpp"

#include <deal.II/base/quadrature.h>
#include <deal.II/fe/fe_values.h>

#include <stdexcept>

namespace cellbreak::fem {

using namespace dealii;

// The reference point of a grain is the mean of its x-dof support points (any point gives
// the same rigid motions; the mean keeps the levers of order one).
RigidGrains::RigidGrains(const Discretisation& d, double length) {
  const auto n = d.dof_handler.n_dofs();
  const auto& fe = d.fe;
  grain.assign(n, 0);
  component.assign(n, 0);
  lever.assign(n, 0.0);
  std::vector<Point<2>> where(n);
  const Quadrature<2> support(fe.get_unit_support_points());
  FEValues<2> values(d.mapping, fe, support, update_quadrature_points);
  std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
  for (const auto& cell : d.dof_handler.active_cell_iterators()) {
    values.reinit(cell);
    cell->get_dof_indices(dofs);
    for (unsigned int i = 0; i < dofs.size(); ++i) {
      grain[dofs[i]] = cell->material_id();
      component[dofs[i]] = static_cast<unsigned char>(fe.system_to_component_index(i).first);
      where[dofs[i]] = values.quadrature_point(i);
    }
    n_grains = std::max(n_grains, static_cast<unsigned int>(cell->material_id()) + 1);
  }
  std::vector<Point<2>> sum(n_grains);
  std::vector<double> count(n_grains, 0.0);
  for (types::global_dof_index k = 0; k < n; ++k)
    if (component[k] == 0) {
      sum[grain[k]] += where[k];
      count[grain[k]] += 1.0;
    }
  for (unsigned int g = 0; g < n_grains; ++g)
    if (count[g] == 0.0) throw std::logic_error("fem: a grain without nodes");
  for (types::global_dof_index k = 0; k < n; ++k) {
    const Point<2> c = sum[grain[k]] / count[grain[k]];
    lever[k] = component[k] == 0 ? -(where[k][1] - c[1]) / length : (where[k][0] - c[0]) / length;
  }
}

std::vector<double> project(const RigidGrains& rigid, const Vector<double>& v,
                            const std::vector<types::global_dof_index>& order) {
  std::vector<double> reduced(rigid.n_reduced(), 0.0);
  for (const auto d : order) {
    reduced[rigid.translation(d)] += v[d];
    reduced[rigid.rotation(d)] += rigid.lever[d] * v[d];
  }
  return reduced;
}

void expand(const RigidGrains& rigid, const std::vector<double>& x, Vector<double>& v) {
  for (types::global_dof_index d = 0; d < v.size(); ++d)
    v[d] = x[rigid.translation(d)] + rigid.lever[d] * x[rigid.rotation(d)];
}

}  // namespace cellbreak::fem
