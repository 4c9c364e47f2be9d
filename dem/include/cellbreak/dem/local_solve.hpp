// The local problems of the NLGS solver: for one contact point with its 2x2 Delassus
// block W and free relative velocity u_f (the velocity the point would have without its
// own impulse), find the impulse r = (r_n, r_t) and the end-of-step relative velocity
// u = u_f + W r that satisfy the point's law. Each regime (stick, opening at the
// tensile cap, sliding at the shear cap, both; Coulomb contact: separate, stick, slide)
// is its own small function; the solve_* functions pick the one consistent regime.
// Conventions: n points from body a to body b, t = (-n_y, n_x); u is the velocity of b
// relative to a (u_n > 0 opening); r is the impulse on b (-r on a), r_n > 0 compression.
#pragma once

#include <cmath>
#include <cstdint>
#include <initializer_list>

namespace cellbreak::dem {

// Symmetric positive definite 2x2 block [[w00, w01], [w01, w11]] in the (n, t) frame, with
// its inverse [[i00, i01], [i01, i11]] and 1/w00, 1/w11 cached by make_local_block: the
// local solves run millions of times per second, and a division costs as much as the rest
// of a stick solve.
struct LocalBlock {
  double w00 = 0.0;
  double w01 = 0.0;
  double w11 = 0.0;
  double i00 = 0.0;
  double i01 = 0.0;
  double i11 = 0.0;
  double inv_w00 = 0.0;
  double inv_w11 = 0.0;
};

inline LocalBlock make_local_block(double w00, double w01, double w11) {
  const double det = w00 * w11 - w01 * w01;
  return {w00, w01, w11, w11 / det, -w01 / det, w00 / det, 1.0 / w00, 1.0 / w11};
}

enum class LocalRegime : std::uint8_t {
  kStick,           // u = 0 (bond intact, or contact sticking)
  kOpening,         // bond: r_n at the tensile cap, u_n >= 0; contact: separated, r = 0
  kSliding,         // r_t at the shear cap (bond) or on the Coulomb cone (contact)
  kOpeningSliding,  // bond only: both caps reached
};

struct LocalImpulse {
  double r_n = 0.0;
  double r_t = 0.0;
  LocalRegime regime = LocalRegime::kStick;
};

// Regimes of a bond point (caps are impulses: force cap per point times the time step;
// `sign` = +1 when the point slides with u_t > 0, so that r_t = -sign * cap_t).
inline LocalImpulse bond_stick(const LocalBlock& w, double uf_n, double uf_t);
inline LocalImpulse bond_yield_tension(const LocalBlock& w, double uf_n, double uf_t, double cap_n);
inline LocalImpulse bond_yield_shear(const LocalBlock& w, double uf_n, double uf_t, double cap_t,
                                     double sign);
inline LocalImpulse bond_yield_both(double cap_n, double cap_t, double sign);

// Plateau bond point: r_n >= -cap_n (compression unlimited), |r_t| <= cap_t, u = 0 inside
// the caps, u_n >= 0 at the tensile cap, u_t opposite to r_t at the shear cap.
inline LocalImpulse solve_plateau_bond(const LocalBlock& w, double uf_n, double uf_t, double cap_n,
                                       double cap_t);

// Regimes of a unilateral Coulomb contact.
inline LocalImpulse contact_separate();
inline LocalImpulse contact_stick(const LocalBlock& w, double uf_n, double uf_t);
inline LocalImpulse contact_slide(const LocalBlock& w, double uf_n, double uf_t, double mu,
                                  double sign);

// Signorini + Coulomb: r_n >= 0, u_n >= 0, r_n u_n = 0; |r_t| <= mu r_n, sliding opposes u_t.
inline LocalImpulse solve_coulomb_contact(const LocalBlock& w, double uf_n, double uf_t, double mu);

// Mohr-brittle bond point: the Coulomb cone of slope `slope` = Ct/Cn shifted so that its
// apex sits at the tensile cap r_n = -cap_n; any regime but kStick means the bond fails.
inline LocalImpulse solve_mohr_bond(const LocalBlock& w, double uf_n, double uf_t, double cap_n,
                                    double slope);

// Defined here so that the NLGS sweep inlines them (they are its innermost work).

namespace local_solve_detail {

// Relative slack on the consistency checks: round-off of a 2x2 solve, not physics.
inline constexpr double kSlack = 1e-12;

inline bool at_least(double value, double bound, double scale) {
  return value >= bound - local_solve_detail::kSlack * scale;
}

}  // namespace local_solve_detail

inline LocalImpulse bond_stick(const LocalBlock& w, double uf_n, double uf_t) {
  return {-(w.i00 * uf_n + w.i01 * uf_t), -(w.i01 * uf_n + w.i11 * uf_t), LocalRegime::kStick};
}

inline LocalImpulse bond_yield_tension(const LocalBlock& w, double uf_n, double uf_t,
                                       double cap_n) {
  (void)uf_n;
  const double r_n = -cap_n;
  return {r_n, -(uf_t + w.w01 * r_n) * w.inv_w11, LocalRegime::kOpening};
}

inline LocalImpulse bond_yield_shear(const LocalBlock& w, double uf_n, double uf_t, double cap_t,
                                     double sign) {
  (void)uf_t;
  const double r_t = -sign * cap_t;
  return {-(uf_n + w.w01 * r_t) * w.inv_w00, r_t, LocalRegime::kSliding};
}

inline LocalImpulse bond_yield_both(double cap_n, double cap_t, double sign) {
  return {-cap_n, -sign * cap_t, LocalRegime::kOpeningSliding};
}

inline LocalImpulse solve_plateau_bond(const LocalBlock& w, double uf_n, double uf_t, double cap_n,
                                       double cap_t) {
  // A strictly convex QP on a box (min r'Wr/2 + uf'r): exactly one regime is consistent.
  const double scale_r = cap_n + cap_t;
  const double scale_u = std::abs(uf_n) + std::abs(uf_t);
  const LocalImpulse stick = bond_stick(w, uf_n, uf_t);
  if (local_solve_detail::at_least(stick.r_n, -cap_n, scale_r) &&
      std::abs(stick.r_t) <= cap_t * (1 + local_solve_detail::kSlack)) {
    return stick;
  }
  auto u_n = [&](const LocalImpulse& r) { return uf_n + w.w00 * r.r_n + w.w01 * r.r_t; };
  auto u_t = [&](const LocalImpulse& r) { return uf_t + w.w01 * r.r_n + w.w11 * r.r_t; };
  const LocalImpulse tension = bond_yield_tension(w, uf_n, uf_t, cap_n);
  if (std::abs(tension.r_t) <= cap_t * (1 + local_solve_detail::kSlack) &&
      local_solve_detail::at_least(u_n(tension), 0.0, scale_u)) {
    return tension;
  }
  for (const double sign : {1.0, -1.0}) {
    const LocalImpulse shear = bond_yield_shear(w, uf_n, uf_t, cap_t, sign);
    if (local_solve_detail::at_least(shear.r_n, -cap_n, scale_r) &&
        local_solve_detail::at_least(sign * u_t(shear), 0.0, scale_u)) {
      return shear;
    }
  }
  for (const double sign : {1.0, -1.0}) {
    const LocalImpulse both = bond_yield_both(cap_n, cap_t, sign);
    if (local_solve_detail::at_least(u_n(both), 0.0, scale_u) &&
        local_solve_detail::at_least(sign * u_t(both), 0.0, scale_u)) {
      return both;
    }
  }
  // Only reached through round-off at a regime boundary: the corner on the side of u_t.
  return bond_yield_both(cap_n, cap_t, u_t(tension) >= 0.0 ? 1.0 : -1.0);
}

inline LocalImpulse contact_separate() {
  return {0.0, 0.0, LocalRegime::kOpening};
}

inline LocalImpulse contact_stick(const LocalBlock& w, double uf_n, double uf_t) {
  return bond_stick(w, uf_n, uf_t);
}

inline LocalImpulse contact_slide(const LocalBlock& w, double uf_n, double uf_t, double mu,
                                  double sign) {
  (void)uf_t;
  const double r_n = -uf_n / (w.w00 - sign * mu * w.w01);
  return {r_n, -sign * mu * r_n, LocalRegime::kSliding};
}

inline LocalImpulse solve_coulomb_contact(const LocalBlock& w, double uf_n, double uf_t,
                                          double mu) {
  if (uf_n >= 0.0) return contact_separate();
  const LocalImpulse stick = contact_stick(w, uf_n, uf_t);
  if (stick.r_n >= 0.0 && std::abs(stick.r_t) <= mu * stick.r_n * (1 + local_solve_detail::kSlack))
    return stick;
  // The stick impulse leaves the cone on the side of its r_t: slide the other way.
  const double first = stick.r_t > 0.0 ? -1.0 : 1.0;
  const double scale_u = std::abs(uf_n) + std::abs(uf_t);
  for (const double sign : {first, -first}) {
    const LocalImpulse slide = contact_slide(w, uf_n, uf_t, mu, sign);
    const double u_t = uf_t + w.w01 * slide.r_n + w.w11 * slide.r_t;
    if (slide.r_n >= 0.0 && local_solve_detail::at_least(sign * u_t, 0.0, scale_u)) return slide;
  }
  return contact_slide(w, uf_n, uf_t, mu, first);
}

inline LocalImpulse solve_mohr_bond(const LocalBlock& w, double uf_n, double uf_t, double cap_n,
                                    double slope) {
  // Shift r_n' = r_n + cap_n: then it is a Coulomb contact with free velocity uf - W (cap_n, 0).
  LocalImpulse r = solve_coulomb_contact(w, uf_n - w.w00 * cap_n, uf_t - w.w01 * cap_n, slope);
  r.r_n -= cap_n;
  return r;
}

}  // namespace cellbreak::dem
