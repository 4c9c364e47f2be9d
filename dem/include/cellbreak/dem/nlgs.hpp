// Non-linear Gauss-Seidel over the flat interaction records: for each active record in
// the fixed order, read the relative velocity from the bodies, solve the point's law
// (solve_local), apply the impulse change to the two bodies in place. Converged when the
// quadratic-mean relative change of the impulses over one sweep,
// sqrt(sum |r_new - r_old|^2 / sum |r_new|^2), is below the tolerance; the iteration cap
// bounds the work and the caller counts the unconverged steps. No allocation inside.
#pragma once

#include <cstdint>
#include <span>

#include "cellbreak/dem/bodies.hpp"
#include "cellbreak/dem/interaction.hpp"

namespace cellbreak::dem {

struct NlgsSettings {
  double tolerance = 1e-5;
  int max_iterations = 2000;
};

struct NlgsStats {
  int iterations = 0;
  double residual = 0.0;
  bool converged = false;
  std::int64_t local_solves = 0;
};

// Relative velocity (b relative to a) of record k from the current body velocities.
inline void relative_velocity(const Interaction& k, const Bodies& bodies, double& u_n,
                              double& u_t) {
  const double tx = -k.ny, ty = k.nx;
  const double dvx = bodies.vx[k.b] - bodies.vx[k.a];
  const double dvy = bodies.vy[k.b] - bodies.vy[k.a];
  u_n = dvx * k.nx + dvy * k.ny + bodies.omega[k.b] * k.kb_n - bodies.omega[k.a] * k.ka_n;
  u_t = dvx * tx + dvy * ty + bodies.omega[k.b] * k.kb_t - bodies.omega[k.a] * k.ka_t;
}

// Adds the velocity change of an impulse (d_n, d_t) of record k to its two bodies.
inline void apply_impulse(const Interaction& k, double d_n, double d_t, Bodies& bodies) {
  const double px = d_n * k.nx - d_t * k.ny;
  const double py = d_n * k.ny + d_t * k.nx;
  bodies.vx[k.a] -= bodies.inv_mass_x[k.a] * px;
  bodies.vy[k.a] -= bodies.inv_mass_y[k.a] * py;
  bodies.omega[k.a] -= bodies.inv_inertia[k.a] * (k.ka_n * d_n + k.ka_t * d_t);
  bodies.vx[k.b] += bodies.inv_mass_x[k.b] * px;
  bodies.vy[k.b] += bodies.inv_mass_y[k.b] * py;
  bodies.omega[k.b] += bodies.inv_inertia[k.b] * (k.kb_n * d_n + k.kb_t * d_t);
}

// Lever arms and Delassus block of a record from its point, normal and bodies.
void prepare_interaction(Interaction& k, const Bodies& bodies, std::span<const double> x,
                         std::span<const double> y);

NlgsStats solve_nlgs(std::span<Interaction> interactions, Bodies& bodies,
                     const NlgsSettings& settings);

}  // namespace cellbreak::dem
