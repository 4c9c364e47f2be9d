// CohesiveModel's read-only state and outputs: the load parameter, the platen forces and
// contacts, energies, per-bond results, interface segments, stresses and the solution file.
#include <deal.II/base/mpi.h>

#include "cellbreak/meshes/bond_force.hpp"
#include "cohesive_model.hpp"
#include "cohesive_model_impl.hpp"
#include "solution_output.hpp"

namespace cellbreak::fem {

using namespace dealii;

double CohesiveModel::lambda() const {
  return impl_->lambda;
}
double CohesiveModel::lateral_expansion() const {
  return impl_->u[impl_->extremes.right_dof] - impl_->u[impl_->extremes.left_dof];
}
std::array<double, 2> CohesiveModel::platen_forces() const {
  return impl_->platen_loading ? impl_->platens->forces() : std::array<double, 2>{0.0, 0.0};
}
std::vector<meshes::PlatenPointForce> CohesiveModel::platen_touching_points() const {
  const Impl& m = *impl_;
  if (!m.platen_loading) return {};
  return m.platens->touching_points(m.discretisation, m.u, m.lambda);
}
InterfaceTotals CohesiveModel::interface_totals() const {
  return impl_->interfaces->totals();
}
double CohesiveModel::bulk_elastic_energy() const {
  if (impl_->rigid) return 0.0;  // a rigid motion stores nothing
  return impl_->bulk.energy(impl_->discretisation, impl_->u);
}
double CohesiveModel::viscous_dissipation() const {
  return impl_->viscous;
}
double CohesiveModel::platen_friction() const {
  return impl_->platen_friction;
}
double CohesiveModel::interface_stiffness() const {
  return impl_->interfaces->law().stiffness;
}
double CohesiveModel::stiffness_modulus() const {
  return impl_->modulus;
}
int CohesiveModel::n_dofs() const {
  return static_cast<int>(impl_->discretisation.dof_handler.n_dofs());
}
bool CohesiveModel::is_root() const {
  return Utilities::MPI::this_mpi_process(impl_->comm) == 0;
}
int CohesiveModel::n_ranks() const {
  return static_cast<int>(Utilities::MPI::n_mpi_processes(impl_->comm));
}
const SolverStatistics& CohesiveModel::statistics() const {
  return impl_->statistics;
}

std::vector<meshes::BondResult> CohesiveModel::bond_results(std::size_t n_bonds) const {
  const auto& m = *impl_;
  const std::vector<InterfaceTally> tallies = m.interfaces->tally_by_bond(n_bonds);
  std::vector<meshes::BondResult> results(n_bonds);
  for (std::size_t b = 0; b < n_bonds; ++b) {
    const auto& t = tallies[b];
    auto& r = results[b];
    r.state = t.state();
    r.force = t.force_on_j;
    r.w = t.length > 0.0 ? t.w / t.length : t.w;
    if (b >= m.bonds.size()) continue;
    const auto [f_n, f_t] = meshes::bond_force_components(r.force, m.bonds[b].normal);
    r.f_n = f_n;
    r.f_t = f_t;
  }
  return results;
}

std::vector<meshes::BondStateKind> CohesiveModel::bond_states(std::size_t n_bonds) const {
  std::vector<meshes::BondStateKind> states;
  states.reserve(n_bonds);
  for (const auto& t : impl_->interfaces->tally_by_bond(n_bonds)) states.push_back(t.state());
  return states;
}

std::vector<meshes::InterfaceSegment> CohesiveModel::interface_segments() const {
  return impl_->interfaces->segments(impl_->u, impl_->bonds);
}

std::vector<std::array<double, 3>> CohesiveModel::stress_at(
    const std::vector<meshes::Vec2>& points) const {
  return impl_->bulk.stress_at(impl_->discretisation, impl_->u, points);
}

void CohesiveModel::write_solution_vtu(const std::filesystem::path& path,
                                       const std::vector<int>& fragment_of_cell) const {
  const auto& m = *impl_;
  fem::write_solution_vtu(m.discretisation, m.u, m.bulk.elasticity(), m.parameters.degree,
                          fragment_of_cell, is_root(), path);
}

}  // namespace cellbreak::fem
