// Non-linear Gauss-Seidel over the flat interaction records: for each active record in
// the fixed order, read the relative velocity from the bodies, solve the point's law
// (solve_local), apply the impulse change to the two bodies in place. Converged when the
// quadratic-mean relative change of the impulses over one sweep,
// sqrt(sum |r_new - r_old|^2 / sum |r_new|^2), is below the tolerance; the iteration cap
// bounds the work and the caller counts the unconverged steps. Between two sweeps the
// acceleration acts: by default the conjugate step (the impulses and bodies move on along the
// last direction, restarted when a sweep changed more than the one before); or, in a step
// still unconverged after `anderson_start` sweeps, the Anderson mixing after every fifth
// further sweep (anderson_mixing.hpp), the body velocities following the mixed impulses; or
// nothing. The step always ends on a sweep, so its impulses satisfy the laws. Allocates only
// in a workspace's first solve of its size or when the mixing starts.
//
// The sweep works on its own compact body array (SweepBody, one 48-byte record per body,
// indexed by the records' slots sa, sb), so that the records of one region of the disk
// touch one region of memory. The records may be split into independent parts (no body
// shared between two parts, platens in none) followed by a serial tail: each iteration
// sweeps the parts (concurrently when a SweepPool is given) and then the tail. The sweep
// order, and so the result, is the same for any number of threads: parts touch disjoint
// bodies, and the residual sums are added part by part in a fixed order.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "cellbreak/dem/bodies.hpp"
#include "cellbreak/dem/interaction.hpp"

namespace cellbreak::dem {

class SweepPool;

// What is done between two sweeps of a step: nothing (plain Gauss-Seidel), the Anderson mixing
// of the impulses, or the conjugate step (the nonsmooth nonlinear conjugate gradient of
// Silcowitz, Niebe and Erleben, 2010: the impulses move on along the last direction).
enum class NlgsAcceleration : std::uint8_t { kNone, kAnderson, kConjugate };

const char* to_string(NlgsAcceleration acceleration);
// The acceleration of that name (none, anderson, conjugate), if any.
std::optional<NlgsAcceleration> nlgs_acceleration_named(std::string_view name);
// The same; throws InputError naming `source` on anything else.
NlgsAcceleration nlgs_acceleration_from_string(std::string_view name, const std::string& source);

struct NlgsSettings {
  double tolerance = 1e-5;
  int max_iterations = 2000;
  // A Simulation sets it from its settings (SimulationSettings::acceleration, the law's default).
  NlgsAcceleration acceleration = NlgsAcceleration::kConjugate;
  int anderson_depth = 5;   // with kAnderson: past iterates mixed (0: none, plain sweeps)
  int anderson_start = 20;  // with kAnderson: plain sweeps before the mixing starts
  // The sweep and the conjugate move as compiled for the x86-64 baseline even where the CPU has
  // AVX2, whose copies are otherwise used: the same bits (a test compares the two), so neither
  // a setting of the run nor recorded.
  bool baseline_instructions = false;
};

struct NlgsStats {
  int iterations = 0;
  double residual = 0.0;
  bool converged = false;
  std::int64_t local_solves = 0;
  int mixed_iterations = 0;    // sweeps followed by an Anderson step
  int conjugate_restarts = 0;  // sweeps that changed the impulses more than the one before
};

// The convergence measure of one sweep: the quadratic-mean relative change of the impulses,
// sqrt(sum |dr|^2 / sum |r|^2) (infinite when the impulses vanished but moved, 0 when nothing
// moved), the one test of the reference and the fast solver alike.
inline double relative_impulse_change(double change, double size) {
  return size > 0.0     ? std::sqrt(change / size)
         : change > 0.0 ? std::numeric_limits<double>::infinity()
                        : 0.0;
}

// What the sweep reads and writes of a body.
struct alignas(64) SweepBody {
  double vx = 0.0, vy = 0.0, omega = 0.0;
  double inv_mass_x = 0.0, inv_mass_y = 0.0, inv_inertia = 0.0;
};

// Relative velocity (b relative to a) of record k from the current body velocities.
template <class V>
inline void relative_velocity_of(const Interaction& k, const V& a, const V& b, double& u_n,
                                 double& u_t) {
  const double tx = -k.ny, ty = k.nx;
  const double dvx = b.vx - a.vx;
  const double dvy = b.vy - a.vy;
  u_n = dvx * k.nx + dvy * k.ny + b.omega * k.kb_n - a.omega * k.ka_n;
  u_t = dvx * tx + dvy * ty + b.omega * k.kb_t - a.omega * k.ka_t;
}

inline void relative_velocity(const Interaction& k, std::span<const SweepBody> bodies, double& u_n,
                              double& u_t) {
  relative_velocity_of(k, bodies[k.sa], bodies[k.sb], u_n, u_t);
}

// The same on the simulation's Bodies (indices a, b).
inline void relative_velocity(const Interaction& k, const Bodies& bodies, double& u_n,
                              double& u_t) {
  const SweepBody a{bodies.vx[k.a], bodies.vy[k.a], bodies.omega[k.a], 0, 0, 0};
  const SweepBody b{bodies.vx[k.b], bodies.vy[k.b], bodies.omega[k.b], 0, 0, 0};
  relative_velocity_of(k, a, b, u_n, u_t);
}

// Adds the velocity change of an impulse (d_n, d_t) of record k to its two bodies.
inline void apply_impulse(const Interaction& k, double d_n, double d_t,
                          std::span<SweepBody> bodies) {
  const double px = d_n * k.nx - d_t * k.ny;
  const double py = d_n * k.ny + d_t * k.nx;
  SweepBody& a = bodies[k.sa];
  a.vx -= a.inv_mass_x * px;
  a.vy -= a.inv_mass_y * py;
  a.omega -= a.inv_inertia * (k.ka_n * d_n + k.ka_t * d_t);
  SweepBody& b = bodies[k.sb];
  b.vx += b.inv_mass_x * px;
  b.vy += b.inv_mass_y * py;
  b.omega += b.inv_inertia * (k.kb_n * d_n + k.kb_t * d_t);
}

// Lever arms and Delassus block of a record from its point, normal and bodies.
void prepare_interaction(Interaction& k, const Bodies& bodies, std::span<const double> x,
                         std::span<const double> y);

// Storage the NLGS keeps from one solve to the next (src/nlgs_workspace.hpp): the sweep's
// ownership of the bodies, the mixing's history, the conjugate sweeps' arrays.
struct NlgsWorkspace;

// `part_end`: the ends of the independent parts, increasing; records from
// part_end.back() (0 when empty) to the end are the serial tail. `pool` may be null;
// `workspace` too (then the solve uses storage of its own).
NlgsStats solve_nlgs(std::span<Interaction> interactions, std::span<SweepBody> bodies,
                     std::span<const int> part_end, const NlgsSettings& settings,
                     SweepPool* pool = nullptr, NlgsWorkspace* workspace = nullptr);

// Serial NLGS on the simulation's Bodies in record order (slots = body indices).
NlgsStats solve_nlgs(std::span<Interaction> interactions, Bodies& bodies,
                     const NlgsSettings& settings);

// Sweep bodies of `bodies` in body order (slot i = body i), and back.
std::vector<SweepBody> sweep_bodies(const Bodies& bodies);
void copy_velocities(std::span<const SweepBody> from, Bodies& bodies);

}  // namespace cellbreak::dem
