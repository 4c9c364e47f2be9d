// The regularised bond law of one interface quadrature point (docs/design.md, "The bond law"):
// traction, consistent tangent and state update for a given displacement jump, as one pure
// function. Local frame: n from side 0 to side 1, t = n rotated by +90 degrees; the jump is
// u(side 1) - u(side 0). Inside this law sigma > 0 is TENSION (sigma = traction on side 0
// along n); the result files use f_n = -sigma (compression positive).
//
// Shape (docs/fem.md): intact slope K (penalty) up to the caps Cn (tension) and Ct (|shear|),
// compression unlimited; then a plateau at the caps (plastic opening/slip, Dugdale type);
// the caps are scaled by s(w), s = 1 on the plateau w <= w1 and s = sqrt((Gc - w)/A) in a
// short drop of dissipation A = Gc - w1, which is linear in the opening for pure modes; the
// point breaks exactly when w reaches Gc = 2 gamma, whatever the mode mix. Broken: penalty
// unilateral contact with Coulomb friction mu. Backward-Euler return mapping from the last
// converged state, so the function is path independent within a load step.
#pragma once

#include <array>

namespace cellbreak::fem {

struct InterfaceLaw {
  double cn = 10e6;            // tensile cap, Pa
  double ct = 10e6;            // shear cap, Pa
  double gc = 100.0;           // dissipation per unit length at rupture, J/m^2 (2 gamma)
  double mu = 0.4;             // friction after rupture
  double stiffness = 1e15;     // penalty K, Pa/m
  double drop_fraction = 0.3;  // drop dissipation A = drop_fraction * Gc / 2 (>= 2 Q, see .cpp)
  double viscosity = 0.0;      // Gao-Bower: viscous traction viscosity * K * (jump increment)
};

// Contact regime of a broken point: closed and sticking, closed and sliding, open.
enum class ContactRegime { kStick, kSliding, kOpen };

// Converged state of one point (the committed state of the last load step).
struct InterfacePointState {
  double plastic_n = 0.0;  // plastic opening, m
  double plastic_t = 0.0;  // plastic slip (intact) or frictional slip (broken), m
  double w = 0.0;          // dissipated work per unit length, J/m^2
  double friction = 0.0;   // frictional work per unit length after rupture, J/m^2
  bool broken = false;
  double jump_n = 0.0;  // jump at the end of the step (viscous term)
  double jump_t = 0.0;
  // Broken: contact regime of this state (IMPL-EX takes the next step's friction from it).
  ContactRegime contact = ContactRegime::kStick;
};

enum class InterfaceMode { kElastic, kYielding, kBroken };

struct InterfaceResponse {
  double sigma = 0.0;  // normal traction, tension > 0, Pa
  double tau = 0.0;    // tangential traction along t, Pa
  // d(sigma, tau) / d(jump_n, jump_t), row = traction component.
  std::array<std::array<double, 2>, 2> tangent{};
  InterfacePointState state;  // the state if this jump is accepted
  InterfaceMode mode = InterfaceMode::kElastic;
  double viscous_work = 0.0;  // viscous dissipation of this increment per unit length, J/m^2
};

InterfaceResponse evaluate_interface_point(const InterfaceLaw& law,
                                           const InterfacePointState& committed, double jump_n,
                                           double jump_t);

// IMPL-EX (Oliver, Huespe & Cante 2008): the traction comes from the plastic openings
// extrapolated linearly from the last two converged states, p = p_n + ratio (p_n - p_n-1),
// ratio = (this step's pseudo-time increment) / (the last one's), so it is linear in the
// jump with the constant elastic tangent K (no elastic/plateau switching inside a step);
// `state` and `mode` are those of the implicit return mapping at the same jump (what is
// committed, so w still reaches exactly Gc). Broken points keep the implicit normal
// contact; their friction is IMPL-EX too (ratio > 0): tau = K (jump_t - extrapolated slip)
// with the stick tangent K, no friction if the point was open (the state is still the
// implicit Coulomb return mapping). ratio = 0 gives the implicit law for broken points.
InterfaceResponse evaluate_interface_point_implex(const InterfaceLaw& law,
                                                  const InterfacePointState& committed,
                                                  const InterfacePointState& previous, double ratio,
                                                  double jump_n, double jump_t);

// Work per unit length at which the drop starts (w1 = Gc - A).
double drop_start_work(const InterfaceLaw& law);

}  // namespace cellbreak::fem
