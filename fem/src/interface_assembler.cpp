// Interface terms: the law at the matched points, their local residual and tangent in the
// global frame, and the per-bond / per-pair aggregation of the point states.
#include "interface_assembler.hpp"

#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/full_matrix.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "assembly_grid.hpp"
#include "cellbreak/meshes/bond_force.hpp"

namespace cellbreak::fem {

using namespace dealii;

namespace {

// The contribution of one point: traction and tangent of the law in the local frame (n, t)
// turned into the global frame, against the jump's shape functions B_i for the pair's 2 n
// unknowns (a kinematics below fills them). The residual and the tangent are added apart (a
// tangent update recomputes only the latter); each entry sums its points in the same order
// either way.
struct PointContribution {
  unsigned int n = 0;                        // unknowns per side
  std::vector<std::array<double, 2>> shape;  // 2 n jump shape values (x, y), workspace

  void add_residual(const InterfaceResponse& response, const Tensor<1, 2>& normal, double jxw,
                    Vector<double>& r) const {
    const double nx = normal[0], ny = normal[1];
    const double tx = -ny, ty = nx;
    const double traction[2] = {response.sigma * nx + response.tau * tx,
                                response.sigma * ny + response.tau * ty};
    for (unsigned int i = 0; i < 2 * n; ++i)
      r[i] += (shape[i][0] * traction[0] + shape[i][1] * traction[1]) * jxw;
  }
  void add_tangent(const PointTangent& tangent, const Tensor<1, 2>& normal, double jxw,
                   FullMatrix<double>& k) const {
    const double nx = normal[0], ny = normal[1];
    const double tx = -ny, ty = nx;
    const double e[2][2] = {{nx, ny}, {tx, ty}};  // local frame rows: n, t
    double d[2][2] = {};
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b)
        for (int c = 0; c < 2; ++c)
          for (int dd = 0; dd < 2; ++dd) d[c][dd] += tangent[2 * a + b] * e[a][c] * e[b][dd];
    for (unsigned int i = 0; i < 2 * n; ++i)
      for (unsigned int j = 0; j < 2 * n; ++j) {
        double v = 0.0;
        for (int c = 0; c < 2; ++c)
          for (int dd = 0; dd < 2; ++dd) v += shape[i][c] * d[c][dd] * shape[j][dd];
        k(i, j) += v * jxw;
      }
  }
};

// The full dof space through deal.II's face values (elastic grains; rigid grains' projected
// path): the points' displacements from u, B_i = (-N_i on side 0, N_i on side 1).
struct FaceValuesKinematics {
  FaceValuesKinematics(const Discretisation& d, const Vector<double>& u_)
      : u(u_),
        n(d.fe.n_dofs_per_cell()),
        side0(d.mapping, d.fe, d.face_quadrature, update_values),
        side1(d.mapping, d.fe, d.face_quadrature, update_values),
        values0(d.face_quadrature.size(), Vector<double>(2)),
        values1(d.face_quadrature.size(), Vector<double>(2)),
        dofs(n) {}
  void reinit(const FacePair& pair, std::size_t /*p*/) {
    side0.reinit(pair.cell0, pair.face0);
    side1.reinit(pair.cell1, pair.face1);
    side0.get_function_values(u, values0);
    side1.get_function_values(u, values1);
  }
  void indices(const FacePair& pair, std::vector<types::global_dof_index>& both) {
    pair.cell0->get_dof_indices(dofs);
    std::copy(dofs.begin(), dofs.end(), both.begin());
    pair.cell1->get_dof_indices(dofs);
    std::copy(dofs.begin(), dofs.end(), both.begin() + n);
  }
  void shapes(std::size_t /*k*/, unsigned int q, unsigned int q1, PointContribution& point) const {
    for (unsigned int i = 0; i < n; ++i)
      for (unsigned int c = 0; c < 2; ++c) {
        point.shape[i][c] = -side0.shape_value_component(i, q, c);
        point.shape[n + i][c] = side1.shape_value_component(i, q1, c);
      }
  }

  const Vector<double>& u;
  const unsigned int n;
  FEFaceValues<2> side0;
  FEFaceValues<2> side1;
  std::vector<Vector<double>> values0;
  std::vector<Vector<double>> values1;
  std::vector<types::global_dof_index> dofs;
};

// Rigid grains' reduced path: the points' displacements from the two grains' unknowns x, and
// B = (-(1, 0), -(0, 1), -lever0 on side 0; (1, 0), (0, 1), lever1 on side 1), P^T of the
// face values' B exactly.
struct RigidKinematics {
  RigidKinematics(const RigidInterfacePoints& points_, const std::vector<double>& x_,
                  unsigned int nq_)
      : points(points_),
        x(x_),
        nq(nq_),
        values0(nq, Vector<double>(2)),
        values1(nq, Vector<double>(2)) {}
  void reinit(const FacePair& pair, std::size_t p) {
    for (unsigned int q = 0; q < nq; ++q) {
      const std::size_t k = p * nq + q;
      const auto u0 = rigid_displacement(x, points.grain0[k], points.lever0[k]);
      const auto u1 = rigid_displacement(x, points.grain1[k], points.lever1[k]);
      auto& v1 = values1[pair.match[q]];
      values0[q][0] = u0[0];
      values0[q][1] = u0[1];
      v1[0] = u1[0];
      v1[1] = u1[1];
    }
  }
  void indices(const FacePair& pair, std::vector<types::global_dof_index>& both) const {
    const unsigned int g0 = pair.cell0->material_id(), g1 = pair.cell1->material_id();
    for (unsigned int i = 0; i < 3; ++i) {
      both[i] = 3 * g0 + i;
      both[3 + i] = 3 * g1 + i;
    }
  }
  void shapes(std::size_t k, unsigned int /*q*/, unsigned int /*q1*/,
              PointContribution& point) const {
    const Lever& l0 = points.lever0[k];
    const Lever& l1 = points.lever1[k];
    point.shape[0] = {-1.0, 0.0};
    point.shape[1] = {0.0, -1.0};
    point.shape[2] = {-l0[0], -l0[1]};
    point.shape[3] = {1.0, 0.0};
    point.shape[4] = {0.0, 1.0};
    point.shape[5] = {l1[0], l1[1]};
  }

  const RigidInterfacePoints& points;
  const std::vector<double>& x;
  const unsigned int nq;
  const unsigned int n = 3;
  std::vector<Vector<double>> values0;
  std::vector<Vector<double>> values1;
};

}  // namespace

meshes::BondStateKind InterfaceTally::state() const {
  if (points > 0 && broken == points) return meshes::BondStateKind::kBroken;
  if (broken + yielding > 0) return meshes::BondStateKind::kYielding;
  return meshes::BondStateKind::kIntact;
}

InterfaceTerms::InterfaceTerms(std::vector<FacePair> pairs, InterfacePoints points,
                               const InterfaceLaw& law, bool implex, bool symmetric_tangent)
    : pairs_(std::move(pairs)),
      points_(std::move(points)),
      law_(law),
      implex_(implex),
      symmetric_tangent_(symmetric_tangent),
      committed_(points_.weight.size()),
      previous_(points_.weight.size()),
      trial_(points_.weight.size()),
      in_matrix_(points_.weight.size()) {}

PointTangent InterfaceTerms::tangent_of(const InterfaceResponse& response) const {
  const auto& t = response.tangent;
  if (symmetric_tangent_) return {t[0][0], 0.0, 0.0, t[1][1]};
  return {t[0][0], t[0][1], t[1][0], t[1][1]};
}

void InterfaceTerms::evaluate_points(std::size_t p, const std::vector<Vector<double>>& side0,
                                     const std::vector<Vector<double>>& side1, double ratio) {
  const unsigned int nq = points_.per_pair;
  for (unsigned int q = 0; q < nq; ++q) {
    const unsigned int r = pairs_[p].match[q];
    const std::size_t k = p * nq + q;
    const double nx = points_.normal[k][0], ny = points_.normal[k][1];
    const double tx = -ny, ty = nx;
    const double jx = side1[r][0] - side0[q][0];
    const double jy = side1[r][1] - side0[q][1];
    const double jump_n = jx * nx + jy * ny;
    const double jump_t = jx * tx + jy * ty;
    if (implex_ && !(implicit_intact_ && implicit_point_[k]))
      trial_[k] =
          evaluate_interface_point_implex(law_, committed_[k], previous_[k], ratio, jump_n, jump_t);
    else
      trial_[k] = evaluate_interface_point(law_, committed_[k], jump_n, jump_t);
  }
}

// The corrector integrates implicitly the points intact at the step's start whose predictor
// state is still before the drop; points in the drop or breaking in the step keep IMPL-EX.
void InterfaceTerms::set_implicit_intact(bool on) {
  implicit_intact_ = on;
  if (!on) return;
  const double w1 = drop_start_work(law_);
  implicit_point_.assign(trial_.size(), 0);
  for (std::size_t k = 0; k < trial_.size(); ++k)
    implicit_point_[k] =
        !committed_[k].broken && !trial_[k].state.broken && trial_[k].state.w <= w1;
}

void InterfaceTerms::count_regime_switches(std::vector<int>& last,
                                           std::vector<int>& switches) const {
  const double w1 = drop_start_work(law_);
  const double k = law_.stiffness;
  const auto signature = [&](const InterfaceResponse& r) {
    return static_cast<int>(r.mode) * 100 + (r.state.broken ? 50 : 0) +
           (r.tangent[0][0] == k ? 10 : 0) + (r.tangent[1][1] == k ? 1 : 0) +
           (r.state.w > w1 ? 1000 : 0);
  };
  const bool first = last.empty();
  if (first) {
    last.resize(trial_.size());
    switches.assign(trial_.size(), 0);
  }
  for (std::size_t k2 = 0; k2 < trial_.size(); ++k2) {
    const int sig = signature(trial_[k2]);
    if (!first && implicit_point_[k2] && sig != last[k2]) ++switches[k2];
    last[k2] = sig;
  }
}

std::size_t InterfaceTerms::demote_switching_points(const std::vector<int>& switches) {
  std::size_t demoted = 0;
  for (std::size_t k = 0; k < switches.size(); ++k)
    if (implicit_point_[k] && switches[k] > 1) {
      implicit_point_[k] = 0;
      ++demoted;
    }
  return demoted;
}

void InterfaceTerms::assemble(const Discretisation& d, const Vector<double>& u, double ratio,
                              const AssemblyGrid& grid, LinearSystem& system) {
  FaceValuesKinematics kinematics(d, u);
  assemble_pairs(kinematics, ratio, grid, system);
}

void InterfaceTerms::assemble(const RigidInterfacePoints& rigid, const std::vector<double>& x,
                              double ratio, const AssemblyGrid& grid, ReducedSystem& system) {
  RigidKinematics kinematics(rigid, x, points_.per_pair);
  assemble_pairs(kinematics, ratio, grid, system);
}

// Full tangent: every pair's local matrix. Update: only the pairs with a point whose tangent
// differs from the one in the matrix add (new - old); both are on the grid, so the matrix
// is then exactly the one a full assembly would give.
template <typename Kinematics, typename System>
void InterfaceTerms::assemble_pairs(Kinematics& kinematics, double ratio, const AssemblyGrid& grid,
                                    System& system) {
  const unsigned int n = kinematics.n;
  const unsigned int nq = points_.per_pair;
  const bool full = system.with_matrix();
  const bool update = system.updates_matrix();
  PointContribution point{n, std::vector<std::array<double, 2>>(2 * n)};
  std::vector<types::global_dof_index> both(2 * n);
  FullMatrix<double> pair_k(2 * n, 2 * n);
  FullMatrix<double> old_k(2 * n, 2 * n);
  Vector<double> pair_r(2 * n);
  std::vector<PointTangent> old(nq);
  const auto pair_tangent = [&](std::size_t p, const PointTangent* tangents,
                                FullMatrix<double>& k) {
    k = 0.0;
    for (unsigned int q = 0; q < nq; ++q) {
      const std::size_t i = p * nq + q;
      kinematics.shapes(i, q, pairs_[p].match[q], point);
      point.add_tangent(tangents[q], points_.normal[i], points_.weight[i], k);
    }
    round_to_grid(k, grid.stiffness);
  };
  bool any_change = false;
  for (std::size_t p = 0; p < pairs_.size(); ++p) {
    const auto& pair = pairs_[p];
    kinematics.reinit(pair, p);
    evaluate_points(p, kinematics.values0, kinematics.values1, ratio);
    bool changed = false;
    if (full || update)
      for (unsigned int q = 0; q < nq; ++q) {
        const std::size_t k = p * nq + q;
        old[q] = in_matrix_[k];
        in_matrix_[k] = tangent_of(trial_[k]);
        changed = changed || in_matrix_[k] != old[q];
      }
    any_change = any_change || changed;
    if (!pair.cell0->is_locally_owned()) continue;
    if (full) pair_k = 0.0;
    pair_r = 0.0;
    for (unsigned int q = 0; q < nq; ++q) {
      const std::size_t k = p * nq + q;
      kinematics.shapes(k, q, pair.match[q], point);
      point.add_residual(trial_[k], points_.normal[k], points_.weight[k], pair_r);
      if (full) point.add_tangent(in_matrix_[k], points_.normal[k], points_.weight[k], pair_k);
    }
    round_to_grid(pair_r, grid.force);
    if (full) round_to_grid(pair_k, grid.stiffness);
    kinematics.indices(pair, both);
    system.add(pair_k, pair_r, both);
    if (update && changed) {
      pair_tangent(p, &in_matrix_[p * nq], pair_k);
      pair_tangent(p, old.data(), old_k);
      pair_k.add(-1.0, old_k);  // exact: both on the grid
      system.add_tangent(pair_k, both);
    }
  }
  if (update && any_change) system.note_tangent_change();
}

void InterfaceTerms::commit(double& viscous) {
  previous_ = committed_;
  for (std::size_t k = 0; k < trial_.size(); ++k) {
    committed_[k] = trial_[k].state;
    viscous += trial_[k].viscous_work * points_.weight[k];
  }
}

void InterfaceTerms::restore(const std::vector<InterfacePointState>& committed,
                             const std::vector<InterfacePointState>& previous) {
  committed_ = committed;
  previous_ = previous;
}

// The one aggregation: points added in pair order, then point order.
template <typename GroupOf>
std::vector<InterfaceTally> InterfaceTerms::tally(std::size_t n_groups, GroupOf group_of) const {
  std::vector<InterfaceTally> tallies(n_groups);
  const unsigned int nq = points_.per_pair;
  for (std::size_t p = 0; p < pairs_.size(); ++p) {
    auto& t = tallies[group_of(p)];
    for (unsigned int q = 0; q < nq; ++q) {
      const std::size_t k = p * nq + q;
      const auto& r = trial_[k];
      const double nx = points_.normal[k][0], ny = points_.normal[k][1];
      const double w = points_.weight[k];
      // Traction on side 0 is sigma n + tau t; side 1 gets its opposite.
      t.force_on_j.x -= (r.sigma * nx - r.tau * ny) * w;
      t.force_on_j.y -= (r.sigma * ny + r.tau * nx) * w;
      t.w += r.state.w * w;
      t.length += w;
      ++t.points;
      if (r.state.broken)
        ++t.broken;
      else if (r.state.w > 0.0)
        ++t.yielding;
    }
  }
  return tallies;
}

std::vector<InterfaceTally> InterfaceTerms::tally_by_bond(std::size_t n_bonds) const {
  return tally(n_bonds, [&](std::size_t p) { return static_cast<std::size_t>(pairs_[p].bond); });
}

std::vector<InterfaceTally> InterfaceTerms::tally_by_pair() const {
  return tally(pairs_.size(), [](std::size_t p) { return p; });
}

InterfaceTotals InterfaceTerms::totals() const {
  InterfaceTotals totals;
  for (std::size_t k = 0; k < trial_.size(); ++k) {
    const auto& r = trial_[k];
    const double w = points_.weight[k];
    totals.sigma_mean += r.sigma * w;
    totals.tau_mean += r.tau * w;
    totals.jump_n_mean += r.state.jump_n * w;
    totals.jump_t_mean += r.state.jump_t * w;
    totals.dissipated += r.state.w * w;
    totals.friction += r.state.friction * w;
    totals.elastic += 0.5 * (r.sigma * r.sigma + r.tau * r.tau) / law_.stiffness * w;
    totals.max_penetration = std::max(totals.max_penetration, -r.state.jump_n);
    totals.length += w;
    ++totals.points;
    if (r.state.broken) ++totals.broken_points;
  }
  if (totals.length > 0.0) {
    totals.sigma_mean /= totals.length;
    totals.tau_mean /= totals.length;
    totals.jump_n_mean /= totals.length;
    totals.jump_t_mean /= totals.length;
  }
  std::size_t n_bonds = 0;
  for (const auto& pair : pairs_)
    n_bonds = std::max(n_bonds, static_cast<std::size_t>(pair.bond) + 1);
  for (const auto& bond : tally_by_bond(n_bonds)) {
    const auto state = bond.state();
    if (bond.points == 0) continue;
    if (state == meshes::BondStateKind::kBroken) ++totals.broken_bonds;
    if (state == meshes::BondStateKind::kYielding) ++totals.yielding_bonds;
  }
  return totals;
}

std::vector<meshes::InterfaceSegment> InterfaceTerms::segments(
    const Vector<double>& u, const std::vector<meshes::Bond>& bonds) const {
  std::vector<meshes::InterfaceSegment> segments;
  const auto tallies = tally_by_pair();
  for (std::size_t p = 0; p < pairs_.size(); ++p) {
    const auto& pair = pairs_[p];
    const auto& t = tallies[p];
    meshes::InterfaceSegment s;
    Point<2> ends[2];
    for (unsigned int v = 0; v < 2; ++v) {
      const unsigned int cv = GeometryInfo<2>::face_to_cell_vertices(pair.face0, v);
      ends[v] = pair.cell0->vertex(cv);
      ends[v][0] += u[pair.cell0->vertex_dof_index(cv, 0)];
      ends[v][1] += u[pair.cell0->vertex_dof_index(cv, 1)];
    }
    s.p0 = {ends[0][0], ends[0][1]};
    s.p1 = {ends[1][0], ends[1][1]};
    s.bond = pair.bond;
    s.state = t.state();
    s.w_over_gc = t.w / t.length / law_.gc;
    const auto [f_n, f_t] = meshes::bond_force_components(
        t.force_on_j, bonds[static_cast<std::size_t>(pair.bond)].normal);
    s.f_n = f_n / t.length;
    s.f_t = f_t / t.length;
    segments.push_back(s);
  }
  return segments;
}

// IMPL-EX's error is measured against the implicit return mapping at the same jump (what
// the traction would be if the law were not extrapolated): at a point that starts to yield in
// the step it is K times the step's plastic increment, at a point that breaks the traction
// it still carries.
InterfaceStepMeasure InterfaceTerms::step_measure() const {
  InterfaceStepMeasure m;
  for (std::size_t k = 0; k < trial_.size(); ++k) {
    const auto& r = trial_[k];
    const auto& c = committed_[k];
    const double weight = points_.weight[k];
    m.dissipation += (r.state.w - c.w) * weight;
    add_integration_error(k, m);
    if (c.broken) continue;
    if (r.state.broken) {
      ++m.broken_points;
    } else {
      m.max_plastic_increment =
          std::max(m.max_plastic_increment, std::abs(r.state.plastic_n - c.plastic_n) +
                                                std::abs(r.state.plastic_t - c.plastic_t));
    }
    if (!implex_ || implicit_intact_) continue;
    const InterfaceResponse implicit =
        evaluate_interface_point(law_, c, r.state.jump_n, r.state.jump_t);
    const double error = std::hypot(r.sigma - implicit.sigma, r.tau - implicit.tau);
    m.implex_error += error * weight;
    m.implex_error_max = std::max(m.implex_error_max, error);
  }
  return m;
}

// T_used against T_law at the same jump: the traction that is in equilibrium against the
// one the implicit return mapping gives (the state committed is always the latter).
void InterfaceTerms::add_integration_error(std::size_t k, InterfaceStepMeasure& m) const {
  if (!implex_ || (implicit_intact_ && implicit_point_[k])) return;
  const auto& r = trial_[k];
  const auto& c = committed_[k];
  const InterfaceResponse implicit =
      evaluate_interface_point(law_, c, r.state.jump_n, r.state.jump_t);
  const double d_sigma = r.sigma - implicit.sigma, d_tau = r.tau - implicit.tau;
  const double weight = points_.weight[k];
  m.integration_defect += std::hypot(d_sigma, d_tau) * weight;
  m.integration_work +=
      (d_sigma * (r.state.jump_n - c.jump_n) + d_tau * (r.state.jump_t - c.jump_t)) * weight;
}

}  // namespace cellbreak::fem
