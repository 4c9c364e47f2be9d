#include "cellbreak/fem/interface_law.hpp"

#include <algorithm>
#include <cmath>

namespace cellbreak::fem {
namespace {

// Dissipation A of the drop. The return mapping solves (A - Q) s^2 + P s - (Gc - w) = 0 with
// Q = sum C_i^2 / K; A > Q is needed for a unique, stable root (no snap-back at the point),
// so A never goes below 2 (Cn^2 + Ct^2) / K, and never above Gc.
double drop_work(const InterfaceLaw& law) {
  const double minimum = 2.0 * (law.cn * law.cn + law.ct * law.ct) / law.stiffness;
  return std::min(law.gc, std::max(0.5 * law.drop_fraction * law.gc, minimum));
}

// Broken point: penalty unilateral contact with Coulomb friction, slip from `committed`.
void contact_response(const InterfaceLaw& law, const InterfacePointState& committed, double jump_n,
                      double jump_t, InterfaceResponse& r) {
  const double k = law.stiffness;
  r.mode = InterfaceMode::kBroken;
  r.state.broken = true;
  r.state.w = law.gc;
  r.state.plastic_n = 0.0;
  r.tangent = {};
  if (jump_n >= 0.0) {  // open: no traction; the slip reference follows the faces
    r.sigma = 0.0;
    r.tau = 0.0;
    r.state.plastic_t = jump_t;
    r.state.contact = ContactRegime::kOpen;
    return;
  }
  r.sigma = k * jump_n;  // compression
  const double trial = k * (jump_t - committed.plastic_t);
  const double cap = law.mu * (-r.sigma);
  r.tangent[0][0] = k;
  if (std::abs(trial) <= cap) {
    r.tau = trial;
    r.state.plastic_t = committed.plastic_t;
    r.state.contact = ContactRegime::kStick;
    r.tangent[1][1] = k;
  } else {
    const double sign = trial > 0.0 ? 1.0 : -1.0;
    r.tau = sign * cap;
    r.state.plastic_t = jump_t - r.tau / k;
    r.state.contact = ContactRegime::kSliding;
    r.tangent[1][0] = -sign * law.mu * k;
    // Backward Euler: the sliding traction times the slip of the step.
    r.state.friction = committed.friction + cap * std::abs(r.state.plastic_t - committed.plastic_t);
  }
}

}  // namespace

InterfaceLaw interface_law_for(const meshes::Material& material, const FemParameters& parameters,
                               double cell_size) {
  InterfaceLaw law;
  law.cn = material.cn;
  law.ct = material.ct;
  law.gc = 2.0 * material.gamma;
  law.mu = material.mu;
  // Rigid grains have no modulus to scale the penalty on: its own default, the opening at
  // the cap Cn/K 1e-4 of the law's delta_c = Gc/Cn (docs/fem.md "Rigid grains").
  if (parameters.interface_stiffness > 0.0)
    law.stiffness = parameters.interface_stiffness;
  else if (parameters.grains == "rigid")
    law.stiffness = 1e4 * material.cn * material.cn / law.gc;
  else
    law.stiffness = parameters.alpha * material.young / cell_size;
  law.drop_fraction = parameters.drop_fraction;
  law.viscosity = parameters.viscosity;
  return law;
}

double drop_start_work(const InterfaceLaw& law) {
  return law.gc - drop_work(law);
}

namespace {

// The intact point's backward-Euler return mapping onto the caps: which components are at
// their cap (active), the caps' scale s and the work w of the state, or a rupture.
struct CapReturn {
  bool active[2] = {false, false};
  double magnitude[2] = {0.0, 0.0};  // the trial tractions' (tension, |shear|)
  double sign[2] = {1.0, 1.0};
  double s = 1.0;
  double w = 0.0;
  bool on_plateau = true;
  bool broken = false;
};

// The active set grows (at most twice) until no inactive component exceeds its scaled cap.
CapReturn return_to_caps(const InterfaceLaw& law, const InterfacePointState& committed,
                         double trial_n, double trial_t) {
  const double k = law.stiffness;
  const double a = drop_work(law);
  const double w1 = law.gc - a;
  const double cap[2] = {law.cn, law.ct};
  CapReturn c;
  c.magnitude[0] = std::max(trial_n, 0.0);
  c.magnitude[1] = std::abs(trial_t);
  c.sign[1] = trial_t >= 0.0 ? 1.0 : -1.0;
  const double s_old =
      committed.w <= w1 ? 1.0 : std::sqrt(std::max(0.0, (law.gc - committed.w) / a));
  c.active[0] = c.magnitude[0] > cap[0] * s_old;
  c.active[1] = c.magnitude[1] > cap[1] * s_old;
  c.s = s_old;
  c.w = committed.w;
  for (int pass = 0; pass < 3 && (c.active[0] || c.active[1]); ++pass) {
    double p = 0.0;
    double q = 0.0;
    double plateau_work = 0.0;
    for (int i = 0; i < 2; ++i) {
      if (!c.active[i]) continue;
      p += cap[i] * c.magnitude[i] / k;
      q += cap[i] * cap[i] / k;
      plateau_work += cap[i] * (c.magnitude[i] - cap[i]) / k;
    }
    if (committed.w + plateau_work <= w1) {
      c.on_plateau = true;
      c.s = 1.0;
      c.w = committed.w + plateau_work;
    } else {
      c.on_plateau = false;
      const double remaining = law.gc - committed.w;
      const double lead = a - q;
      c.s =
          remaining <= 0.0 ? 0.0 : (-p + std::sqrt(p * p + 4.0 * lead * remaining)) / (2.0 * lead);
      c.s = std::min(c.s, 1.0);
      c.w = w1 + a * (1.0 - c.s * c.s);
    }
    if (c.s <= 1e-12) {
      c.broken = true;
      return c;
    }
    bool grew = false;
    for (int i = 0; i < 2; ++i) {
      if (!c.active[i] && c.magnitude[i] > cap[i] * c.s) {
        c.active[i] = true;
        grew = true;
      }
    }
    if (!grew) break;
  }
  return c;
}

// Gao-Bower viscosity: a traction proportional to the jump's increment in the step.
void add_viscous_traction(const InterfaceLaw& law, const InterfacePointState& committed,
                          double jump_n, double jump_t, InterfaceResponse& r) {
  if (law.viscosity <= 0.0) return;
  const double eta = law.viscosity * law.stiffness;
  const double dn = jump_n - committed.jump_n;
  const double dt = jump_t - committed.jump_t;
  r.sigma += eta * dn;
  r.tau += eta * dt;
  r.tangent[0][0] += eta;
  r.tangent[1][1] += eta;
  r.viscous_work = eta * (dn * dn + dt * dt);
}

}  // namespace

InterfaceResponse evaluate_interface_point(const InterfaceLaw& law,
                                           const InterfacePointState& committed, double jump_n,
                                           double jump_t) {
  InterfaceResponse r;
  r.state = committed;
  r.state.jump_n = jump_n;
  r.state.jump_t = jump_t;
  if (committed.broken) {
    contact_response(law, committed, jump_n, jump_t, r);
    return r;
  }
  const double k = law.stiffness;
  const double a = drop_work(law);
  const double trial_n = k * (jump_n - committed.plastic_n);
  const double trial_t = k * (jump_t - committed.plastic_t);
  const double cap[2] = {law.cn, law.ct};
  const CapReturn c = return_to_caps(law, committed, trial_n, trial_t);

  if (c.broken) {
    InterfacePointState at_rupture = committed;
    // Friction reference: the jump of the last converged state, not the current iterate
    // (which would give a stick tangent with no force behind it: Newton would stall).
    at_rupture.plastic_t = committed.jump_t;
    contact_response(law, at_rupture, jump_n, jump_t, r);
    r.state.jump_n = jump_n;
    r.state.jump_t = jump_t;
    return r;
  }

  const double trial[2] = {trial_n, trial_t};
  double traction[2];
  r.tangent = {};
  for (int i = 0; i < 2; ++i) {
    if (c.active[i]) {
      traction[i] = c.sign[i] * cap[i] * c.s;
    } else {
      traction[i] = trial[i];
      r.tangent[i][i] = k;
    }
  }
  if (!c.on_plateau && (c.active[0] || c.active[1])) {
    double p = 0.0;
    double q = 0.0;
    for (int i = 0; i < 2; ++i) {
      if (!c.active[i]) continue;
      p += cap[i] * c.magnitude[i] / k;
      q += cap[i] * cap[i] / k;
    }
    const double denominator = 2.0 * (a - q) * c.s + p;
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j)
        if (c.active[i] && c.active[j])
          r.tangent[i][j] = -cap[i] * cap[j] * c.s * c.sign[i] * c.sign[j] / denominator;
  }
  r.sigma = traction[0];
  r.tau = traction[1];
  r.state.plastic_n = c.active[0] ? jump_n - traction[0] / k : committed.plastic_n;
  r.state.plastic_t = c.active[1] ? jump_t - traction[1] / k : committed.plastic_t;
  r.state.w = c.w;
  r.mode = (c.active[0] || c.active[1] || committed.w > 0.0) ? InterfaceMode::kYielding
                                                             : InterfaceMode::kElastic;
  add_viscous_traction(law, committed, jump_n, jump_t, r);
  return r;
}

InterfaceResponse evaluate_interface_point_implex(const InterfaceLaw& law,
                                                  const InterfacePointState& committed,
                                                  const InterfacePointState& previous, double ratio,
                                                  double jump_n, double jump_t) {
  InterfaceResponse r = evaluate_interface_point(law, committed, jump_n, jump_t);
  if (committed.broken) {
    if (ratio <= 0.0) return r;
    // Coulomb friction switches stick/slip and the slip direction inside Newton; with the
    // penalty K far stiffer than the grains a sliding point's zero tangential stiffness
    // lets the iterates overshoot and cycle (a fresh wedge under a platen did so at every
    // step size). IMPL-EX as for the cohesive slip: linear in the jump, tangent K, the
    // slip extrapolated while sliding; a point that was open carries no friction.
    const double k = law.stiffness;
    const bool closed = jump_n < 0.0;
    r.sigma = closed ? k * jump_n : 0.0;
    r.tangent = {};
    if (closed) r.tangent[0][0] = k;
    if (committed.contact == ContactRegime::kOpen) {
      r.tau = 0.0;
      return r;
    }
    const bool sliding = committed.contact == ContactRegime::kSliding && previous.broken &&
                         previous.contact != ContactRegime::kOpen;
    const double pt =
        committed.plastic_t + (sliding ? ratio * (committed.plastic_t - previous.plastic_t) : 0.0);
    r.tau = k * (jump_t - pt);
    r.tangent[1][1] = k;
    return r;
  }
  // A point that was intact at the previous step keeps its extrapolated traction for the
  // step in which the implicit update breaks it; the contact law takes over next step.
  const double k = law.stiffness;
  const double pn = committed.plastic_n + ratio * (committed.plastic_n - previous.plastic_n);
  const double pt = committed.plastic_t + ratio * (committed.plastic_t - previous.plastic_t);
  r.sigma = k * (jump_n - pn);
  r.tau = k * (jump_t - pt);
  r.tangent = {};
  r.tangent[0][0] = k;
  r.tangent[1][1] = k;
  if (law.viscosity > 0.0) {
    const double eta = law.viscosity * k;
    r.sigma += eta * (jump_n - committed.jump_n);
    r.tau += eta * (jump_t - committed.jump_t);
    r.tangent[0][0] += eta;
    r.tangent[1][1] += eta;
  }
  return r;
}

}  // namespace cellbreak::fem
