// Plane-stress elasticity of the grains: element matrices, residual, energy, point stresses.
#include "bulk_elasticity.hpp"

#include <deal.II/fe/fe_values.h>

#include <stdexcept>

#include "assembly_grid.hpp"

namespace cellbreak::fem {

using namespace dealii;

SymmetricTensor<4, 2> plane_stress_tensor(double young, double poisson) {
  const double lambda = young * poisson / (1.0 - poisson * poisson);
  const double mu = young / (2.0 * (1.0 + poisson));
  SymmetricTensor<4, 2> c;
  for (unsigned int i = 0; i < 2; ++i)
    for (unsigned int j = 0; j < 2; ++j)
      for (unsigned int k = 0; k < 2; ++k)
        for (unsigned int l = 0; l < 2; ++l)
          c[i][j][k][l] = (i == j && k == l ? lambda : 0.0) + (i == k && j == l ? mu : 0.0) +
                          (i == l && j == k ? mu : 0.0);
  return c;
}

BulkElasticity::BulkElasticity(const Discretisation& d, const SymmetricTensor<4, 2>& elasticity,
                               double stiffness_quantum)
    : elasticity_(elasticity) {
  FEValues<2> values(d.mapping, d.fe, d.cell_quadrature, update_gradients | update_JxW_values);
  const FEValuesExtractors::Vector displacement(0);
  const unsigned int n = d.fe.n_dofs_per_cell();
  matrices_.assign(d.triangulation.n_active_cells(), FullMatrix<double>(n, n));
  std::vector<SymmetricTensor<2, 2>> strain(n);
  for (const auto& cell : d.dof_handler.active_cell_iterators()) {
    values.reinit(cell);
    auto& k = matrices_[cell->active_cell_index()];
    for (unsigned int q = 0; q < d.cell_quadrature.size(); ++q) {
      for (unsigned int i = 0; i < n; ++i)
        strain[i] = values[displacement].symmetric_gradient(i, q);
      for (unsigned int i = 0; i < n; ++i) {
        const SymmetricTensor<2, 2> stress = elasticity_ * strain[i];
        for (unsigned int j = 0; j < n; ++j) k(i, j) += (stress * strain[j]) * values.JxW(q);
      }
    }
    round_to_grid(k, stiffness_quantum);
  }
}

void BulkElasticity::assemble(const Discretisation& d, const Vector<double>& u,
                              const AssemblyGrid& grid, LinearSystem& system) const {
  const unsigned int n = d.fe.n_dofs_per_cell();
  std::vector<types::global_dof_index> dofs(n);
  Vector<double> cell_u(n);
  Vector<double> cell_r(n);
  for (const auto& cell : d.dof_handler.active_cell_iterators()) {
    if (!cell->is_locally_owned()) continue;
    cell->get_dof_indices(dofs);
    for (unsigned int i = 0; i < n; ++i) cell_u[i] = u[dofs[i]];
    const auto& k = matrices_[cell->active_cell_index()];
    k.vmult(cell_r, cell_u);
    round_to_grid(cell_r, grid.force);
    system.add(k, cell_r, dofs);
  }
}

double BulkElasticity::energy(const Discretisation& d, const Vector<double>& u) const {
  const unsigned int n = d.fe.n_dofs_per_cell();
  std::vector<types::global_dof_index> dofs(n);
  Vector<double> cell_u(n);
  double energy = 0.0;
  for (const auto& cell : d.dof_handler.active_cell_iterators()) {
    cell->get_dof_indices(dofs);
    for (unsigned int i = 0; i < n; ++i) cell_u[i] = u[dofs[i]];
    energy += 0.5 * matrices_[cell->active_cell_index()].matrix_norm_square(cell_u);
  }
  return energy;
}

std::vector<std::array<double, 3>> BulkElasticity::stress_at(
    const Discretisation& d, const Vector<double>& u,
    const std::vector<meshes::Vec2>& points) const {
  std::vector<std::array<double, 3>> stresses;
  const FEValuesExtractors::Vector displacement(0);
  for (const auto& target : points) {
    const Point<2> p(target.x, target.y);
    std::array<double, 3> sum{};
    int found = 0;
    for (const auto& cell : d.dof_handler.active_cell_iterators()) {
      auto box = cell->bounding_box();
      box.extend(1e-9 * box.side_length(0));
      if (!box.point_inside(p)) continue;
      Point<2> unit;
      try {
        unit = d.mapping.transform_real_to_unit_cell(cell, p);
      } catch (const std::exception&) {
        continue;
      }
      if (!GeometryInfo<2>::is_inside_unit_cell(unit, 1e-10)) continue;
      const Quadrature<2> quadrature(GeometryInfo<2>::project_to_unit_cell(unit));
      FEValues<2> values(d.mapping, d.fe, quadrature, update_gradients);
      values.reinit(cell);
      std::vector<Tensor<2, 2>> gradient(1);
      values[displacement].get_function_gradients(u, gradient);
      SymmetricTensor<2, 2> strain;
      strain[0][0] = gradient[0][0][0];
      strain[1][1] = gradient[0][1][1];
      strain[0][1] = 0.5 * (gradient[0][0][1] + gradient[0][1][0]);
      const SymmetricTensor<2, 2> s = elasticity_ * strain;
      sum[0] += s[0][0];
      sum[1] += s[1][1];
      sum[2] += s[0][1];
      ++found;
    }
    if (found == 0) throw std::invalid_argument("fem: stress point outside the mesh");
    for (auto& v : sum) v /= found;
    stresses.push_back(sum);
  }
  return stresses;
}

}  // namespace cellbreak::fem
