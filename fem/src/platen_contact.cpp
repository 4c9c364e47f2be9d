// Platen contact: the contact and friction law at one boundary point, and its assembly.
#include "platen_contact.hpp"

#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/full_matrix.h>

#include <array>
#include <cmath>

#include "assembly_grid.hpp"

namespace cellbreak::fem {

using namespace dealii;

namespace {

struct PlatenLaw {
  double penalty = 0.0;
  double friction = 0.0;
  bool symmetric_tangent = false;
};

// Force on the body per unit length at one point and its derivatives in u_x, u_y, lambda.
struct PlatenForce {
  double fy = 0.0;  // fx is point.shear
  double dfx_dux = 0.0, dfx_duy = 0.0, dfx_dl = 0.0;
  double dfy_duy = 0.0, dfy_dl = 0.0;
};

// One boundary point against platen `side` (+1 top, -1 bottom) at `gap` (> 0: apart), u_x
// = ux; `point` starts as the committed state and becomes the trial. Returns false when the
// point carries nothing (off the platen, no IMPL-EX spring).
bool platen_point(const PlatenLaw& law, int side, double gap, double ux,
                  const PlatenPoint& committed, const PlatenPoint& previous, double ratio,
                  bool friction_implex, PlatenPoint& point, PlatenForce& f) {
  const double penalty = law.penalty;
  point = committed;
  // IMPL-EX friction (not for the probe step or a restored state: ratio 0): the shear is
  // linear in u_x with the stick stiffness K about the slip extrapolated from the two last
  // converged steps, or zero if the point was off the platen; what is committed is the
  // implicit update below (slip, pressure, regime).
  const ContactRegime was = committed.regime;  // used if friction_implex
  if (gap > 0.0) {
    point.slip = ux;
    point.pressure = 0.0;
    point.shear = 0.0;
    point.regime = ContactRegime::kOpen;
    if (!friction_implex || was == ContactRegime::kOpen) return false;
  }
  const double s = static_cast<double>(side);  // dp/du_y = s K (top: +, bottom: -)
  if (gap <= 0.0) {
    point.pressure = -penalty * gap;
    const double shear_trial = penalty * (ux - point.slip);
    const bool stick = std::abs(shear_trial) <= law.friction * point.pressure;
    if (stick) {
      point.shear = -shear_trial;
      point.regime = ContactRegime::kStick;
      f.dfx_dux = -penalty;
    } else {
      const double sign = shear_trial > 0.0 ? 1.0 : -1.0;
      point.shear = -law.friction * point.pressure * sign;
      point.slip = ux - law.friction * point.pressure * sign / penalty;
      point.regime = ContactRegime::kSliding;
      if (!law.symmetric_tangent) f.dfx_duy = -law.friction * sign * s * penalty;
      f.dfx_dl = side > 0 ? -law.friction * sign * penalty : 0.0;
    }
  }
  if (friction_implex) {
    f.dfx_dux = f.dfx_duy = f.dfx_dl = 0.0;
    point.shear = 0.0;
    if (was != ContactRegime::kOpen) {
      const double drift = was == ContactRegime::kSliding && previous.regime != ContactRegime::kOpen
                               ? ratio * (committed.slip - previous.slip)
                               : 0.0;
      point.shear = -penalty * (ux - committed.slip - drift);
      f.dfx_dux = -penalty;
    }
  }
  f.fy = -s * point.pressure;
  f.dfy_duy = gap <= 0.0 ? -penalty : 0.0;
  f.dfy_dl = gap <= 0.0 && side > 0 ? -penalty : 0.0;
  return true;
}

// The full dof space through deal.II's face values (elastic grains; rigid grains' projected
// path): the points' displacements and heights, the shape functions N_i of the cell's dofs.
struct FaceValuesKinematics {
  FaceValuesKinematics(const Discretisation& d, const Vector<double>& u_)
      : u(u_),
        n(d.fe.n_dofs_per_cell()),
        boundary(d.mapping, d.fe, d.face_quadrature, update_values | update_quadrature_points),
        values(d.face_quadrature.size(), Vector<double>(2)),
        dofs(n) {}
  void reinit(const OuterFace& face, std::size_t /*f*/) {
    boundary.reinit(face.cell, face.face);
    boundary.get_function_values(u, values);
  }
  double height(unsigned int q) const { return boundary.quadrature_point(q)[1]; }
  double shape(unsigned int i, unsigned int q, unsigned int c) const {
    return boundary.shape_value_component(i, q, c);
  }
  const std::vector<types::global_dof_index>& indices(const OuterFace& face) {
    face.cell->get_dof_indices(dofs);
    return dofs;
  }

  const Vector<double>& u;
  const unsigned int n;
  FEFaceValues<2> boundary;
  std::vector<Vector<double>> values;
  std::vector<types::global_dof_index> dofs;
};

// Rigid grains' reduced path: the points' displacements from the grain's unknowns x, and the
// shape functions (1, 0), (0, 1), lever of its three unknowns (P^T of the face values' N).
struct RigidKinematics {
  RigidKinematics(const RigidPlatenPoints& points_, const std::vector<double>& x_, unsigned int nq_)
      : points(points_), x(x_), nq(nq_), values(nq, Vector<double>(2)), dofs(3) {}
  void reinit(const OuterFace& /*face*/, std::size_t f) {
    first = f * nq;
    for (unsigned int q = 0; q < nq; ++q) {
      const auto v = rigid_displacement(x, points.grain[first + q], points.lever[first + q]);
      values[q][0] = v[0];
      values[q][1] = v[1];
    }
  }
  double height(unsigned int q) const { return points.height[first + q]; }
  double shape(unsigned int i, unsigned int q, unsigned int c) const {
    return i < 2 ? (i == c ? 1.0 : 0.0) : points.lever[first + q][c];
  }
  const std::vector<types::global_dof_index>& indices(const OuterFace& face) {
    const unsigned int g = face.cell->material_id();
    for (unsigned int i = 0; i < 3; ++i) dofs[i] = 3 * g + i;
    return dofs;
  }

  const RigidPlatenPoints& points;
  const std::vector<double>& x;
  const unsigned int nq;
  const unsigned int n = 3;
  std::size_t first = 0;  // the face's first point
  std::vector<Vector<double>> values;
  std::vector<types::global_dof_index> dofs;
};

}  // namespace

PlatenContact::PlatenContact(std::vector<OuterFace> outer, std::vector<double> weight, double top,
                             double bottom, double penalty, bool symmetric_tangent)
    : outer_(std::move(outer)),
      weight_(std::move(weight)),
      top_(top),
      bottom_(bottom),
      penalty_(penalty),
      symmetric_tangent_(symmetric_tangent),
      committed_(weight_.size()),
      previous_(weight_.size()),
      trial_(weight_.size()),
      in_matrix_(weight_.size()) {}

void PlatenContact::assemble(const Discretisation& d, const Vector<double>& u, double lambda,
                             double ratio, bool implex, const AssemblyGrid& grid,
                             LinearSystem& system) {
  FaceValuesKinematics kinematics(d, u);
  assemble_faces(kinematics, lambda, ratio, implex, grid, system);
}

void PlatenContact::assemble(const RigidPlatenPoints& rigid, const std::vector<double>& x,
                             double lambda, double ratio, bool implex, const AssemblyGrid& grid,
                             ReducedSystem& system) {
  RigidKinematics kinematics(rigid, x, rigid.per_face);
  assemble_faces(kinematics, lambda, ratio, implex, grid, system);
}

// Full tangent: every face's local matrix. Update: only the faces with a point whose
// derivatives differ from those in the matrix add (new - old), exact on the grid (see
// InterfaceTerms::assemble_pairs).
template <typename Kinematics, typename System>
void PlatenContact::assemble_faces(Kinematics& kinematics, double lambda, double ratio, bool implex,
                                   const AssemblyGrid& grid, System& system) {
  const unsigned int n = kinematics.n;
  const unsigned int nq = static_cast<unsigned int>(kinematics.values.size());
  const bool full = system.with_matrix();
  const bool update = system.updates_matrix();
  const bool friction_implex = implex && ratio > 0.0;
  const PlatenLaw law{penalty_, friction_, symmetric_tangent_};
  Vector<double> face_r(n);
  Vector<double> face_rl(n);
  FullMatrix<double> face_k(n, n);
  FullMatrix<double> old_k(n, n);
  std::vector<PlatenTangent> old(nq);
  // The face's tangent from its points' derivatives (kinematics reinit'ed on face f).
  const auto face_tangent = [&](std::size_t f, const PlatenTangent* tangents,
                                FullMatrix<double>& k) {
    k = 0.0;
    for (unsigned int q = 0; q < nq; ++q) {
      const auto& t = tangents[q];
      if (t == PlatenTangent{}) continue;  // carries nothing
      const double jxw = weight_[f * nq + q];
      for (unsigned int i = 0; i < n; ++i) {
        const double nix = kinematics.shape(i, q, 0);
        const double niy = kinematics.shape(i, q, 1);
        for (unsigned int j = 0; j < n; ++j) {
          const double njx = kinematics.shape(j, q, 0);
          const double njy = kinematics.shape(j, q, 1);
          k(i, j) -= (nix * (t[0] * njx + t[1] * njy) + niy * t[2] * njy) * jxw;
        }
      }
    }
    round_to_grid(k, grid.stiffness);
  };
  const double top = top_ - lambda;
  top_force_ = 0.0;
  bottom_force_ = 0.0;
  bool any_change = false;
  for (std::size_t f = 0; f < outer_.size(); ++f) {
    const auto& face = outer_[f];
    kinematics.reinit(face, f);
    const auto& values = kinematics.values;
    const bool mine = face.cell->is_locally_owned();
    bool any = false;
    bool changed = false;
    face_r = 0.0;
    face_rl = 0.0;
    for (unsigned int q = 0; q < nq; ++q) {
      const std::size_t k = f * nq + q;
      const double y = kinematics.height(q) + values[q][1];
      const double gap = face.platen > 0 ? top - y : y - bottom_;
      PlatenForce force;
      const bool carries = platen_point(law, face.platen, gap, values[q][0], committed_[k],
                                        previous_[k], ratio, friction_implex, trial_[k], force);
      if (full || update) {
        old[q] = in_matrix_[k];
        in_matrix_[k] = {force.dfx_dux, force.dfx_duy, force.dfy_duy};
        changed = changed || in_matrix_[k] != old[q];
      }
      if (!carries) continue;
      any = true;
      const PlatenPoint& point = trial_[k];
      const double jxw = weight_[k];
      (face.platen > 0 ? top_force_ : bottom_force_) += point.pressure * jxw;
      if (!mine) continue;
      for (unsigned int i = 0; i < n; ++i) {
        const double nix = kinematics.shape(i, q, 0);
        const double niy = kinematics.shape(i, q, 1);
        face_r[i] -= (nix * point.shear + niy * force.fy) * jxw;
        face_rl[i] -= (nix * force.dfx_dl + niy * force.dfy_dl) * jxw;
      }
    }
    any_change = any_change || changed;
    if (!mine) continue;
    const auto& dofs = kinematics.indices(face);
    if (any) {
      round_to_grid(face_r, grid.force);
      round_to_grid(face_rl, grid.stiffness);  // N per m of platen displacement
      if (full) face_tangent(f, &in_matrix_[f * nq], face_k);
      system.add(face_k, face_r, dofs);
      system.add_lambda(face_rl, dofs);
    }
    if (update && changed) {
      face_tangent(f, &in_matrix_[f * nq], face_k);
      face_tangent(f, old.data(), old_k);
      face_k.add(-1.0, old_k);  // exact: both on the grid
      system.add_tangent(face_k, dofs);
    }
  }
  if (update && any_change) system.note_tangent_change();
}

std::vector<meshes::PlatenPointForce> PlatenContact::touching_points(const Discretisation& d,
                                                                     const Vector<double>& u,
                                                                     double lambda) const {
  const unsigned int nq = d.face_quadrature.size();
  const PlatenLaw law{penalty_, friction_, symmetric_tangent_};
  FEFaceValues<2> boundary(d.mapping, d.fe, d.face_quadrature,
                           update_values | update_quadrature_points);
  std::vector<Vector<double>> values(nq, Vector<double>(2));
  const double top = top_ - lambda;
  std::vector<meshes::PlatenPointForce> out;
  for (std::size_t f = 0; f < outer_.size(); ++f) {
    const auto& face = outer_[f];
    boundary.reinit(face.cell, face.face);
    boundary.get_function_values(u, values);
    for (unsigned int q = 0; q < nq; ++q) {
      const std::size_t k = f * nq + q;
      const Point<2> x = boundary.quadrature_point(q);
      const double gap =
          face.platen > 0 ? top - (x[1] + values[q][1]) : x[1] + values[q][1] - bottom_;
      if (gap > 0.0) continue;
      PlatenPoint point;
      PlatenForce force;
      platen_point(law, face.platen, gap, values[q][0], committed_[k], previous_[k], 0.0, false,
                   point, force);
      const double jxw = weight_[k];
      out.push_back({face.platen > 0 ? meshes::Platen::kTop : meshes::Platen::kBottom,
                     static_cast<int>(face.cell->material_id()),
                     {x[0], x[1]},
                     {point.shear * jxw, force.fy * jxw}});
    }
  }
  return out;
}

// Platen friction of the step, backward Euler: the sliding shear mu p times the move of the
// slip reference (zero when the point sticks; p = 0 when it is open).
void PlatenContact::commit(double& work) {
  for (std::size_t k = 0; k < trial_.size(); ++k)
    work +=
        friction_ * trial_[k].pressure * std::abs(trial_[k].slip - committed_[k].slip) * weight_[k];
  previous_ = committed_;
  committed_ = trial_;
}

std::vector<double> PlatenContact::slips() const {
  std::vector<double> slips;
  for (const auto& p : committed_) slips.push_back(p.slip);
  return slips;
}

void PlatenContact::restore_slips(const std::vector<double>& slips) {
  for (std::size_t k = 0; k < committed_.size(); ++k) committed_[k].slip = slips[k];
}

}  // namespace cellbreak::fem
