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
  const double w1 = law.gc - a;
  const auto softening = [&](double w) {
    return w <= w1 ? 1.0 : std::sqrt(std::max(0.0, (law.gc - w) / a));
  };

  const double trial_n = k * (jump_n - committed.plastic_n);
  const double trial_t = k * (jump_t - committed.plastic_t);
  const double magnitude[2] = {std::max(trial_n, 0.0), std::abs(trial_t)};
  const double sign[2] = {1.0, trial_t >= 0.0 ? 1.0 : -1.0};
  const double cap[2] = {law.cn, law.ct};
  const double s_old = softening(committed.w);

  bool active[2] = {magnitude[0] > cap[0] * s_old, magnitude[1] > cap[1] * s_old};
  double s = s_old;
  double w = committed.w;
  bool on_plateau = true;
  bool broken = false;
  for (int pass = 0; pass < 3 && (active[0] || active[1]); ++pass) {
    double p = 0.0;
    double q = 0.0;
    double plateau_work = 0.0;
    for (int i = 0; i < 2; ++i) {
      if (!active[i]) continue;
      p += cap[i] * magnitude[i] / k;
      q += cap[i] * cap[i] / k;
      plateau_work += cap[i] * (magnitude[i] - cap[i]) / k;
    }
    if (committed.w + plateau_work <= w1) {
      on_plateau = true;
      s = 1.0;
      w = committed.w + plateau_work;
    } else {
      on_plateau = false;
      const double remaining = law.gc - committed.w;
      const double lead = a - q;
      s = remaining <= 0.0 ? 0.0 : (-p + std::sqrt(p * p + 4.0 * lead * remaining)) / (2.0 * lead);
      s = std::min(s, 1.0);
      w = w1 + a * (1.0 - s * s);
    }
    if (s <= 1e-12) {
      broken = true;
      break;
    }
    bool grew = false;
    for (int i = 0; i < 2; ++i) {
      if (!active[i] && magnitude[i] > cap[i] * s) {
        active[i] = true;
        grew = true;
      }
    }
    if (!grew) break;
  }

  if (broken) {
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
    if (active[i]) {
      traction[i] = sign[i] * cap[i] * s;
    } else {
      traction[i] = trial[i];
      r.tangent[i][i] = k;
    }
  }
  if (!on_plateau && (active[0] || active[1])) {
    double p = 0.0;
    double q = 0.0;
    for (int i = 0; i < 2; ++i) {
      if (!active[i]) continue;
      p += cap[i] * magnitude[i] / k;
      q += cap[i] * cap[i] / k;
    }
    const double denominator = 2.0 * (a - q) * s + p;
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j)
        if (active[i] && active[j])
          r.tangent[i][j] = -cap[i] * cap[j] * s * sign[i] * sign[j] / denominator;
  }
  r.sigma = traction[0];
  r.tau = traction[1];
  r.state.plastic_n = active[0] ? jump_n - traction[0] / k : committed.plastic_n;
  r.state.plastic_t = active[1] ? jump_t - traction[1] / k : committed.plastic_t;
  r.state.w = w;
  r.mode = (active[0] || active[1] || committed.w > 0.0) ? InterfaceMode::kYielding
                                                         : InterfaceMode::kElastic;

  if (law.viscosity > 0.0) {
    const double eta = law.viscosity * k;
    const double dn = jump_n - committed.jump_n;
    const double dt = jump_t - committed.jump_t;
    r.sigma += eta * dn;
    r.tau += eta * dt;
    r.tangent[0][0] += eta;
    r.tangent[1][1] += eta;
    r.viscous_work = eta * (dn * dn + dt * dt);
  }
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
