// Rigid grains (private to fem/): the linearised rigid motion of every grain,
// u(x) = u_c + theta/L (-(y - y_c), x - x_c), as a map from the grain's three unknowns
// (u_cx, u_cy, theta; theta is the rotation times the length L, so that all three are
// displacements) to its dofs, the 2N x 3 matrix P of each grain. Two paths use it
// (docs/fem.md, "Rigid grains"): the reduced one assembles the interface and platen terms
// directly on the grains' unknowns (reduced_system.hpp, rigid_points.hpp); the projected
// one, its reference, assembles in the full dof space as for elastic grains (without the
// bulk, whose strain energy vanishes for a linear rigid motion), projects the residual and
// the tangent, P^T r and P^T K P, and expands the solution, P x. Every loop runs in the
// partition-independent dof order, so that N ranks repeat the serial run bit for bit.
#pragma once

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/vector.h>

#include <array>
#include <vector>

#include "discretisation.hpp"

namespace cellbreak::fem {

struct RigidGrains {
  // Grains are the cells' material ids (the sample's cell ids); L = `length`; `order`: the
  // partition-independent dof order (root_solver.hpp), in which the grains' centres are summed.
  RigidGrains(const Discretisation& d, double length,
              const std::vector<dealii::types::global_dof_index>& order);

  unsigned int n_grains = 0;
  double length = 1.0;
  std::vector<dealii::Point<2>> centre;  // by grain: the mean of its x-dof support points
  // By grain, P^T P = [[n_x, 0, s_x], [0, n_y, s_y], [s_x, s_y, s_2]] as (n_x, n_y, s_x, s_y,
  // s_2): n_x, n_y its x and y dofs, s_x, s_y the sums of their levers, s_2 of the squares.
  std::vector<std::array<double, 5>> gram;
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
  // The lever of theta at x in grain g: (-(y - y_c), x - x_c) / L.
  std::array<double, 2> lever_at(unsigned int g, const dealii::Point<2>& x) const {
    return {-(x[1] - centre[g][1]) / length, (x[0] - centre[g][0]) / length};
  }
};

// P^T v, summed in `order` (the partition-independent dof order).
std::vector<double> project(const RigidGrains& rigid, const dealii::Vector<double>& v,
                            const std::vector<dealii::types::global_dof_index>& order);
// P x on every dof.
void expand(const RigidGrains& rigid, const std::vector<double>& x, dealii::Vector<double>& v);
// The grains' unknowns of a rigid field u = P x: x again (to round-off), the least-squares
// fit (P^T P)^-1 P^T u of each grain, P^T u summed in `order`.
std::vector<double> restrict_to_grains(const RigidGrains& rigid, const dealii::Vector<double>& u,
                                       const std::vector<dealii::types::global_dof_index>& order);

}  // namespace cellbreak::fem
