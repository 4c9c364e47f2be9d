// Rigid grains (private to fem/): the linearised rigid motion of every grain,
// u(x) = u_c + theta/L (-(y - y_c), x - x_c), as a map from the grain's three unknowns
// (u_cx, u_cy, theta; theta is the rotation times the length L, so that all three are
// displacements) to its dofs, the 2N x 3 matrix P of each grain. The model is assembled in
// the full dof space as for elastic grains (without the bulk, whose strain energy vanishes
// for a linear rigid motion); the residual and the tangent are projected, P^T r and
// P^T K P, and the solution expanded, P x. Every loop runs in the partition-independent dof
// order, so that N ranks repeat the serial run bit for bit. docs/fem.md, "Rigid grains".
#pragma once

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/vector.h>

#include <vector>

#include "discretisation.hpp"

namespace cellbreak::fem {

struct RigidGrains {
  // Grains are the cells' material ids (the sample's cell ids); L = `length`.
  RigidGrains(const Discretisation& d, double length);

  unsigned int n_grains = 0;
  // By deal.II dof: its grain, its component (0: x, 1: y) and the lever of theta in it,
  // -(y - y_c)/L for x, (x - x_c)/L for y.
  std::vector<unsigned int> grain;
  std::vector<unsigned char> component;
  std::vector<double> lever;

  unsigned int n_reduced() const { return 3 * n_grains; }
  // Reduced index of a dof's translation and of its grain's rotation.
  unsigned int translation(dealii::types::global_dof_index d) const {
    return 3 * grain[d] + component[d];
  }
  unsigned int rotation(dealii::types::global_dof_index d) const { return 3 * grain[d] + 2; }
};

// P^T v, summed in `order` (the partition-independent dof order).
std::vector<double> project(const RigidGrains& rigid, const dealii::Vector<double>& v,
                            const std::vector<dealii::types::global_dof_index>& order);
// P x on every dof.
void expand(const RigidGrains& rigid, const std::vector<double>& x, dealii::Vector<double>& v);

}  // namespace cellbreak::fem
