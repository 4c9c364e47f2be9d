// The rigid-motion map of every grain and the projections through it.
#include "rigid_grains.hpp"

#include <deal.II/base/quadrature.h>
#include <deal.II/fe/fe_values.h>

#include <stdexcept>

namespace cellbreak::fem {

using namespace dealii;

// The reference point of a grain is the mean of its x-dof support points (any point gives
// the same rigid motions; the mean keeps the levers of order one).
RigidGrains::RigidGrains(const Discretisation& d, double length_,
                         const std::vector<types::global_dof_index>& order)
    : length(length_) {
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
  for (const auto k : order)
    if (component[k] == 0) {
      sum[grain[k]] += where[k];
      count[grain[k]] += 1.0;
    }
  centre.resize(n_grains);
  for (unsigned int g = 0; g < n_grains; ++g) {
    if (count[g] == 0.0) throw std::logic_error("fem: a grain without nodes");
    centre[g] = sum[g] / count[g];
  }
  for (types::global_dof_index k = 0; k < n; ++k)
    lever[k] = lever_at(grain[k], where[k])[component[k]];
  gram.assign(n_grains, std::array<double, 5>{});
  for (const auto k : order) {
    auto& s = gram[grain[k]];
    s[component[k]] += 1.0;
    s[2 + component[k]] += lever[k];
    s[4] += lever[k] * lever[k];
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

std::vector<double> restrict_to_grains(const RigidGrains& rigid, const Vector<double>& u,
                                       const std::vector<types::global_dof_index>& order) {
  const unsigned int ng = rigid.n_grains;
  const std::vector<double> b = project(rigid, u, order);
  std::vector<double> x(3 * ng, 0.0);
  for (unsigned int g = 0; g < ng; ++g) {
    const auto [nx, ny, sx, sy, s2] = rigid.gram[g];
    const double bx = b[3 * g], by = b[3 * g + 1], bt = b[3 * g + 2];
    // Eliminate the translations: (s2 - sx^2/nx - sy^2/ny) theta = bt - sx bx/nx - sy by/ny.
    const double theta = (bt - sx * bx / nx - sy * by / ny) / (s2 - sx * sx / nx - sy * sy / ny);
    x[3 * g] = (bx - sx * theta) / nx;
    x[3 * g + 1] = (by - sy * theta) / ny;
    x[3 * g + 2] = theta;
  }
  return x;
}

}  // namespace cellbreak::fem
