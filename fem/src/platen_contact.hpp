// The rigid platens (private to fem/): penalty contact with Coulomb friction between the
// outer boundary and two horizontal platens, the top one moved down by lambda, the bottom
// one fixed; implicit friction, or IMPL-EX friction about the slip extrapolated from the
// last two converged steps. Assembles the residual, dF/dlambda and the tangent, and
// integrates the platen forces and their frictional work.
#pragma once

#include <deal.II/lac/vector.h>

#include <array>
#include <vector>

#include "cellbreak/fem/interface_law.hpp"
#include "cellbreak/meshes/platen_contact_set.hpp"
#include "discretisation.hpp"
#include "face_pairs.hpp"
#include "linear_system.hpp"
#include "reduced_system.hpp"
#include "rigid_points.hpp"

namespace cellbreak::fem {

struct PlatenPoint {
  double slip = 0.0;                            // friction reference position of u_x
  double pressure = 0.0;                        // normal force per unit length (compression > 0)
  double shear = 0.0;                           // f_x on the body per unit length
  ContactRegime regime = ContactRegime::kOpen;  // kOpen: not touching the platen
};

// The derivatives of one point's force that enter the tangent (dfx/dux, dfx/duy, dfy/duy per
// unit length); zero when the point carries nothing.
using PlatenTangent = std::array<double, 3>;

class PlatenContact {
 public:
  // top, bottom: the platens' initial heights (the highest and lowest mesh points).
  PlatenContact(std::vector<OuterFace> outer, std::vector<double> weight, double top, double bottom,
                double penalty, bool symmetric_tangent);

  void set_friction(double friction) { friction_ = friction; }
  double height() const { return top_ - bottom_; }
  const std::vector<OuterFace>& faces() const { return outer_; }

  // Every rank evaluates every point; faces of cells this rank owns are added. ratio:
  // IMPL-EX extrapolation ratio (0: implicit friction). A tangent update adds only the
  // faces whose points' derivatives changed since the last assembly with a matrix.
  void assemble(const Discretisation& d, const dealii::Vector<double>& u, double lambda,
                double ratio, bool implex, const AssemblyGrid& grid, LinearSystem& system);
  // Rigid grains, the reduced path: the same points and law on the grains' unknowns x.
  void assemble(const RigidPlatenPoints& rigid, const std::vector<double>& x, double lambda,
                double ratio, bool implex, const AssemblyGrid& grid, ReducedSystem& system);
  std::array<double, 2> forces() const { return {top_force_, bottom_force_}; }  // N
  // Accepts the trial state; adds the step's frictional work (J) to `work`.
  void commit(double& work);
  std::vector<double> slips() const;  // committed
  // The points that touch a platen in the state (u, lambda) with the committed slips, and
  // their forces: the contact set result.json records (docs/fem.md, "Platens and control").
  std::vector<meshes::PlatenPointForce> touching_points(const Discretisation& d,
                                                        const dealii::Vector<double>& u,
                                                        double lambda) const;
  void restore_slips(const std::vector<double>& slips);

 private:
  // The one loop of both assemblies (see InterfaceTerms::assemble_pairs).
  template <typename Kinematics, typename System>
  void assemble_faces(Kinematics& kinematics, double lambda, double ratio, bool implex,
                      const AssemblyGrid& grid, System& system);

  std::vector<OuterFace> outer_;
  std::vector<double> weight_;  // JxW, face * n_face_points + q
  double top_ = 0.0;
  double bottom_ = 0.0;
  double penalty_ = 0.0;
  bool symmetric_tangent_ = false;  // see InterfaceTerms
  double friction_ = 0.4;
  std::vector<PlatenPoint> committed_;
  std::vector<PlatenPoint> previous_;  // IMPL-EX: the step before
  std::vector<PlatenPoint> trial_;
  std::vector<PlatenTangent> in_matrix_;  // each point's derivatives in the global matrix
  double top_force_ = 0.0;
  double bottom_force_ = 0.0;
};

}  // namespace cellbreak::fem
