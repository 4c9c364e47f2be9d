#include "cellbreak/dem/bond_law.hpp"

#include "cellbreak/meshes/error.hpp"

namespace cellbreak::dem {

const char* to_string(BondLaw law) {
  return law == BondLaw::kMohrBrittle ? "mohr-brittle" : "plateau";
}

BondLaw bond_law_from_string(std::string_view name, const std::string& source) {
  if (name == "plateau") return BondLaw::kPlateau;
  if (name == "mohr-brittle") return BondLaw::kMohrBrittle;
  throw InputError(source + ": unknown bond law '" + std::string(name) +
                   "' (plateau, mohr-brittle)");
}

const char* to_string(BreakMode mode) {
  switch (mode) {
    case BreakMode::kTension:
      return "tension";
    case BreakMode::kShear:
      return "shear";
    case BreakMode::kNone:
      break;
  }
  return "";
}

PointLaw point_law(BondLaw law) {
  return law == BondLaw::kMohrBrittle ? PointLaw::kMohrBond : PointLaw::kPlateauBond;
}

bool end_of_step_update(BondLaw law, const meshes::Material& material, const Interaction& record,
                        double ue_n, double ue_t, int step, BondPointState& state) {
  state.r_n = record.r_n;
  state.r_t = record.r_t;
  if (law == BondLaw::kPlateau) {
    // w = int (Cn d delta_n+ + Ct |d delta_t|): the cap impulse times the end velocity is
    // the work of this step at the plateau (zero while the point sticks).
    state.w_n += -record.r_n * ue_n / state.half_length;
    state.w_t += -record.r_t * ue_t / state.half_length;
    if (record.regime != LocalRegime::kStick) state.yielded = true;
    if (state.w_n + state.w_t < 2.0 * material.gamma) return false;
    state.mode = state.w_n >= state.w_t ? BreakMode::kTension : BreakMode::kShear;
  } else {
    state.w_n += -record.r_n * ue_n / state.half_length;
    state.w_t += -record.r_t * ue_t / state.half_length;
    if (record.regime == LocalRegime::kStick) return false;
    state.mode = record.regime == LocalRegime::kSliding ? BreakMode::kShear : BreakMode::kTension;
  }
  state.broken = true;
  state.broke_step = step;
  state.r_n = state.r_t = 0.0;
  return true;
}

}  // namespace cellbreak::dem
