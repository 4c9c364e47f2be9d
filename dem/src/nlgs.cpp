#include "cellbreak/dem/nlgs.hpp"

#include <cmath>
#include <limits>

namespace cellbreak::dem {

void prepare_interaction(Interaction& k, const Bodies& bodies, std::span<const double> x,
                         std::span<const double> y) {
  const double tx = -k.ny, ty = k.nx;
  const double ax = k.px - x[k.a], ay = k.py - y[k.a];
  const double bx = k.px - x[k.b], by = k.py - y[k.b];
  k.ka_n = ax * k.ny - ay * k.nx;
  k.ka_t = ax * ty - ay * tx;
  k.kb_n = bx * k.ny - by * k.nx;
  k.kb_t = bx * ty - by * tx;
  // W = sum over the two bodies of H M^-1 H^T, per velocity component.
  auto add = [&](int i, double kn, double kt) {
    const double mx = bodies.inv_mass_x[i], my = bodies.inv_mass_y[i];
    const double mi = bodies.inv_inertia[i];
    k.w.w00 += mx * k.nx * k.nx + my * k.ny * k.ny + mi * kn * kn;
    k.w.w01 += mx * k.nx * tx + my * k.ny * ty + mi * kn * kt;
    k.w.w11 += mx * tx * tx + my * ty * ty + mi * kt * kt;
  };
  k.w = {};
  add(k.a, k.ka_n, k.ka_t);
  add(k.b, k.kb_n, k.kb_t);
}

NlgsStats solve_nlgs(std::span<Interaction> interactions, Bodies& bodies,
                     const NlgsSettings& settings) {
  NlgsStats stats;
  for (int it = 1; it <= settings.max_iterations; ++it) {
    double change = 0.0;
    double size = 0.0;
    for (Interaction& k : interactions) {
      if (!k.active) continue;
      double u_n, u_t;
      relative_velocity(k, bodies, u_n, u_t);
      const double uf_n = u_n - (k.w.w00 * k.r_n + k.w.w01 * k.r_t);
      const double uf_t = u_t - (k.w.w01 * k.r_n + k.w.w11 * k.r_t);
      const LocalImpulse r = solve_local(k, uf_n, uf_t);
      const double d_n = r.r_n - k.r_n;
      const double d_t = r.r_t - k.r_t;
      apply_impulse(k, d_n, d_t, bodies);
      k.r_n = r.r_n;
      k.r_t = r.r_t;
      k.regime = r.regime;
      change += d_n * d_n + d_t * d_t;
      size += r.r_n * r.r_n + r.r_t * r.r_t;
      ++stats.local_solves;
    }
    stats.iterations = it;
    stats.residual = size > 0.0     ? std::sqrt(change / size)
                     : change > 0.0 ? std::numeric_limits<double>::infinity()
                                    : 0.0;
    if (stats.residual <= settings.tolerance) {
      stats.converged = true;
      break;
    }
  }
  return stats;
}

}  // namespace cellbreak::dem
