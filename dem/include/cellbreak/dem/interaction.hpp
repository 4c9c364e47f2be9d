// The flat interaction record the NLGS sweep works on (Box2D's "prepared constraint"):
// the two body indices, the local frame, the lever arms, the 2x2 Delassus block, the caps
// and friction of the point's law, its impulse and its begin-of-step relative velocity.
// One record per contact point: bond points (two per bond) and detected contacts alike.
// solve_local() is the law as a function of one record: the sweep never looks further.
#pragma once

#include <cstddef>
#include <cstdint>

#include "cellbreak/dem/local_solve.hpp"

namespace cellbreak::dem {

// What law the point obeys during this step.
enum class PointLaw : std::uint8_t {
  kPlateauBond,  // intact/yielding plateau bond point (caps cap_n, cap_t)
  kMohrBond,     // intact mohr-brittle bond point (cap_n, cone slope in `mu`)
  kContact,      // unilateral contact with Coulomb friction `mu`
};

// 256 bytes, aligned on a cache line: what the sweep reads is on the first three lines of
// each record and what the conjugate move reads (active, r_n, r_t) on the first, where with
// the fields in the order of the build they straddled four and two (bit-identical; figures:
// docs/measurements.md, "the record's layout").
struct alignas(64) Interaction {
  // What the sweep reads.
  int sa = 0, sb = 0;  // slots of a and b in the sweep's body array (SweepBody)
  PointLaw law = PointLaw::kContact;
  bool active = true;  // Moreau viability: false -> impulse kept at zero
  LocalRegime regime = LocalRegime::kStick;
  double r_n = 0.0, r_t = 0.0;    // impulse on b
  double nx = 0.0, ny = 1.0;      // normal; tangent t = (-ny, nx)
  double ka_n = 0.0, ka_t = 0.0;  // (point - centroid_a) x n, x t
  double kb_n = 0.0, kb_t = 0.0;
  LocalBlock w;
  double cap_n = 0.0;  // tensile cap impulse of the point (Cn * lc/2 * h)
  double cap_t = 0.0;  // shear cap impulse (Ct * lc/2 * h)
  double mu = 0.0;     // Coulomb coefficient, or the cone slope Ct/Cn of a mohr bond
  // What the step reads before and after the solve.
  int a = 0;            // body index (cells first, then bottom and top platen)
  int b = 0;            // n points from a to b
  int bond_point = -1;  // 2 * bond + end for a bond point, -1 for a detected contact
  int feature_a = 0;    // detected contact: its key is (a, b, feature_a, feature_b)
  int feature_b = 0;
  int part = 0;                   // independent part of the sweep (the number of parts: the tail)
  double px = 0.0, py = 0.0;      // contact point (world)
  double gap = 0.0;               // normal gap at the predicted configuration (contacts)
  double ub_n = 0.0, ub_t = 0.0;  // relative velocity at the beginning of the step
};
static_assert(sizeof(Interaction) == 256);
static_assert(offsetof(Interaction, r_t) + sizeof(double) <= 64);
static_assert(offsetof(Interaction, mu) + sizeof(double) <= 192);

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
