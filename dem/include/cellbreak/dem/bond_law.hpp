// The bond-law family of the DEM (docs/design.md, "The bond law"): which law
// glues the cells, and the persistent state of one bond point (each bond has two, at the
// ends of its shared edge, each carrying half of the bond length). During a step the law
// is the local solve of the point's Interaction record (interaction.hpp); at the end of
// the step end_of_step_update() advances the point's state: the plateau law accumulates
// the dissipated work w and breaks the point at w >= Gc = 2 gamma; the mohr-brittle law
// breaks it as soon as it ends a step opening or sliding. A broken point is a unilateral
// Coulomb contact at the same material points as long as its sibling holds.
//
// The whole law, from this file: the caps a live point's record carries (set_live_point_law,
// below: Cn lc/2 h and Ct lc/2 h as impulses, the cone slope of mohr-brittle); the regimes of
// the local problem each law solves (local_solve.hpp: solve_plateau_bond, solve_mohr_bond,
// solve_coulomb_contact); the dispatch from a record to its regime solve (solve_local,
// interaction.hpp); the work, rupture and break mode at the end of the step
// (end_of_step_update, bond_law.cpp). The design and its closed forms: docs/dem.md, "Rigid
// limit of the bond law at velocity level".
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "cellbreak/dem/interaction.hpp"
#include "cellbreak/meshes/sample.hpp"

namespace cellbreak::dem {

enum class BondLaw : std::uint8_t { kPlateau, kMohrBrittle };

const char* to_string(BondLaw law);
// Throws InputError naming `source` on an unknown name.
BondLaw bond_law_from_string(std::string_view name, const std::string& source);

enum class BreakMode : std::uint8_t { kNone, kTension, kShear };
const char* to_string(BreakMode mode);

struct BondPointState {
  meshes::Vec2 local_i;      // the edge end in the frame of cell i
  meshes::Vec2 local_j;      // the same material point in the frame of cell j
  meshes::Vec2 normal_i;     // bond normal in the frame of cell i
  double half_length = 0.0;  // lc / 2
  bool broken = false;
  bool yielded = false;                      // has been at a cap at the end of some step
  double w_n = 0.0;                          // dissipated work per unit length in opening, J/m^2
  double w_t = 0.0;                          // ... in sliding
  double r_n = 0.0, r_t = 0.0;               // last impulse (warm start, output)
  LocalRegime regime = LocalRegime::kStick;  // of the last step's solution
  int broke_step = -1;
  BreakMode mode = BreakMode::kNone;
};

// The point law of a live bond point under `law`.
PointLaw point_law(BondLaw law);

// The step's law of a live bond point on its record k: the point law, the caps as impulses over
// the step h (Cn lc/2 h in tension, Ct lc/2 h in shear) and, for mohr-brittle, the cone slope
// Ct/Cn in `mu`.
inline void set_live_point_law(BondLaw law, const meshes::Material& material, double half_length,
                               double h, Interaction& k) {
  k.law = point_law(law);
  k.cap_n = material.cn * half_length * h;
  k.cap_t = material.ct * half_length * h;
  k.mu = law == BondLaw::kMohrBrittle ? material.ct / material.cn : 0.0;
}

// Advances a live point after the step's solve: `dissipated` = -r . u_end (J per m of
// thickness) from the record. Returns true when the point breaks at this step.
bool end_of_step_update(BondLaw law, const meshes::Material& material, const Interaction& record,
                        double ue_n, double ue_t, int step, BondPointState& state);

}  // namespace cellbreak::dem
