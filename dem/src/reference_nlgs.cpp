#include "cellbreak/dem/reference_nlgs.hpp"

#include <cmath>
#include <limits>

namespace cellbreak::dem {

NlgsStats solve_nlgs_reference(std::span<Interaction> records, std::span<SweepBody> bodies,
                               const NlgsSettings& settings) {
  NlgsStats stats;
  for (int it = 1; it <= settings.max_iterations; ++it) {
    double change = 0.0, size = 0.0;  // sum |r_new - r_old|^2 and sum |r_new|^2 over the sweep
    for (Interaction& k : records) {
      if (!k.active) continue;  // Moreau viability: its impulse stays zero
      double u_n, u_t;
      relative_velocity(k, bodies, u_n, u_t);  // u = H v, with every impulse applied so far
      // The free relative velocity of this point: u without its own impulse, u - W r.
      const double uf_n = u_n - (k.w.w00 * k.r_n + k.w.w01 * k.r_t);
      const double uf_t = u_t - (k.w.w01 * k.r_n + k.w.w11 * k.r_t);
      const LocalImpulse r = solve_local(k, uf_n, uf_t);  // the law of this one point
      const double d_n = r.r_n - k.r_n;
      const double d_t = r.r_t - k.r_t;
      apply_impulse(k, d_n, d_t, bodies);  // v += M^-1 H^T (r_new - r_old) on both bodies
      k.r_n = r.r_n;
      k.r_t = r.r_t;
      k.regime = r.regime;
      change += d_n * d_n + d_t * d_t;
      size += r.r_n * r.r_n + r.r_t * r.r_t;
      ++stats.local_solves;
    }
    stats.iterations = it;
    stats.residual = relative_impulse_change(change, size);
    if (stats.residual <= settings.tolerance) {
      stats.converged = true;
      break;
    }
  }
  return stats;
}

}  // namespace cellbreak::dem
