// The grains' linear elasticity (private to fem/): the plane-stress tensor, the element
// stiffness matrices (constant: small strains; on the assembly grid), their residual and
// energy, and the stress at given points.
#pragma once

#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

#include <array>
#include <vector>

#include "cellbreak/meshes/sample.hpp"
#include "discretisation.hpp"
#include "linear_system.hpp"

namespace cellbreak::fem {

dealii::SymmetricTensor<4, 2> plane_stress_tensor(double young, double poisson);

class BulkElasticity {
 public:
  // Element matrices rounded to the grid of `stiffness_quantum`.
  BulkElasticity(const Discretisation& d, const dealii::SymmetricTensor<4, 2>& elasticity,
                 double stiffness_quantum);

  const dealii::SymmetricTensor<4, 2>& elasticity() const { return elasticity_; }
  // K_e u_e of the cells this rank owns (and K_e with a matrix).
  void assemble(const Discretisation& d, const dealii::Vector<double>& u, const AssemblyGrid& grid,
                LinearSystem& system) const;
  double energy(const Discretisation& d, const dealii::Vector<double>& u) const;  // J
  // {sigma_xx, sigma_yy, sigma_xy} (tension > 0), averaged over the cells that hold the point;
  // throws std::invalid_argument for a point outside the mesh.
  std::vector<std::array<double, 3>> stress_at(const Discretisation& d,
                                               const dealii::Vector<double>& u,
                                               const std::vector<meshes::Vec2>& points) const;

 private:
  dealii::SymmetricTensor<4, 2> elasticity_;
  std::vector<dealii::FullMatrix<double>> matrices_;  // by active cell index
};

}  // namespace cellbreak::fem
