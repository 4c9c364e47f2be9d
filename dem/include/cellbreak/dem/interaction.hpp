// The flat interaction record the NLGS sweep works on (Box2D's "prepared constraint"):
// the two body indices, the local frame, the lever arms, the 2x2 Delassus block, the caps
// and friction of the point's law, its impulse and its begin-of-step relative velocity.
// One record per contact point: bond points (two per bond) and detected contacts alike.
// solve_local() is the law as a function of one record: the sweep never looks further.
#pragma once

#include <cstdint>

#include "cellbreak/dem/local_solve.hpp"

namespace cellbreak::dem {

// What law the point obeys during this step.
enum class PointLaw : std::uint8_t {
  kPlateauBond,  // intact/yielding plateau bond point (caps cap_n, cap_t)
  kMohrBond,     // intact mohr-brittle bond point (cap_n, cone slope in `mu`)
  kContact,      // unilateral contact with Coulomb friction `mu`
};

struct Interaction {
  int a = 0;            // body index (cells first, then bottom and top platen)
  int b = 0;            // n points from a to b
  int bond_point = -1;  // 2 * bond + end for a bond point, -1 for a detected contact
  int feature_a = 0;    // detected contact: its key is (a, b, feature_a, feature_b)
  int feature_b = 0;
  int sa = 0, sb = 0;  // slots of a and b in the sweep's body array (SweepBody)
  int part = 0;        // independent part of the sweep (the number of parts: the tail)
  PointLaw law = PointLaw::kContact;
  bool active = true;             // Moreau viability: false -> impulse kept at zero
  double nx = 0.0, ny = 1.0;      // normal; tangent t = (-ny, nx)
  double px = 0.0, py = 0.0;      // contact point (world)
  double ka_n = 0.0, ka_t = 0.0;  // (point - centroid_a) x n, x t
  double kb_n = 0.0, kb_t = 0.0;
  LocalBlock w;
  double cap_n = 0.0;             // tensile cap impulse of the point (Cn * lc/2 * h)
  double cap_t = 0.0;             // shear cap impulse (Ct * lc/2 * h)
  double mu = 0.0;                // Coulomb coefficient, or the cone slope Ct/Cn of a mohr bond
  double gap = 0.0;               // normal gap at the predicted configuration (contacts)
  double r_n = 0.0, r_t = 0.0;    // impulse on b
  double ub_n = 0.0, ub_t = 0.0;  // relative velocity at the beginning of the step
  LocalRegime regime = LocalRegime::kStick;
};

// The law of one point. Branch on a byte, no virtual call, no allocation.
inline LocalImpulse solve_local(const Interaction& k, double uf_n, double uf_t) {
  switch (k.law) {
    case PointLaw::kPlateauBond:
      return solve_plateau_bond(k.w, uf_n, uf_t, k.cap_n, k.cap_t);
    case PointLaw::kMohrBond:
      return solve_mohr_bond(k.w, uf_n, uf_t, k.cap_n, k.mu);
    case PointLaw::kContact:
      break;
  }
  return solve_coulomb_contact(k.w, uf_n, uf_t, k.mu);
}

}  // namespace cellbreak::dem
