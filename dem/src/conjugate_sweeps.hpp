// The conjugate sweeps of the NLGS (NlgsAcceleration::kConjugate): between two Gauss-Seidel
// sweeps the impulses move on along the last direction, by beta times it, beta being the
// ratio of the squared impulse changes of the last two sweeps (the nonsmooth nonlinear
// conjugate gradient of Silcowitz, Niebe and Erleben, 2010, with the projected Gauss-Seidel
// sweep as its gradient); a sweep that changed the impulses much more than the one before
// restarts the direction from zero. solve_nlgs (nlgs.hpp) drives it: before_sweep() for
// each chunk of the sweep, decide() after the sweep's sums. Storage in the NlgsWorkspace.
#pragma once

#include <cstddef>
#include <span>

#include "cellbreak/dem/interaction.hpp"
#include "cellbreak/dem/nlgs.hpp"

namespace cellbreak::dem {

// The conjugate sweeps' state between two sweeps. The move along the direction is made in
// body space: with p the direction of the impulses, the bodies move by beta * Q, Q = M^-1 H^T p
// kept per body (Q of the next direction = beta * Q + what the sweep changed the body's
// velocity by), so that a move costs a few operations per record and per body instead of an
// impulse applied through the lever arms. Each chunk (a part of the sweep, or the tail) moves
// its own records and the bodies it owns (those only its records and the tail's touch: a
// part's, or the tail's for the platens and the cells touched by tail records only) just
// before its sweep, on the thread that sweeps it, and notes its bodies' velocities; so the
// threads are handed over once per iteration, and the result does not depend on their number.
class ConjugateSweeps {
 public:
  // The bodies each chunk owns are the workspace's SweepOwnership, found by the sweep
  // (SweepChunks) before this is built. `avx2`: the move runs its copy compiled for AVX2 (the same
  // bits; avx2_target.hpp).
  ConjugateSweeps(std::span<Interaction> records, std::span<SweepBody> bodies,
                  std::span<const int> part_end, bool avx2, NlgsWorkspace& workspace);

  // Where chunk c's sweep writes its records' impulse changes.
  double* steps(int c);

  // Before chunk c's sweep: the pending move of its records and owned bodies, then note the
  // owned bodies' velocities (what the sweep changes is measured from them).
  void before_sweep(int c);

  // After a sweep that did not converge, with its sum of squared impulse changes: what the
  // next sweep's chunks do first. Returns true for a restart.
  bool decide(int it, double change);

 private:
  enum class Action { kNone, kStart, kMove };

  void before_sweep_avx2(int c);
  void before_sweep_baseline(int c);
  void move_chunk(int c);  // before_sweep's work, compiled into both

  std::size_t first(int c) const;
  std::size_t offset(int c) const;  // of chunk c's stretch in the per-record arrays
  std::span<Interaction> chunk(int c) const;

  std::span<Interaction> records_;
  std::span<SweepBody> bodies_;
  std::span<const int> part_end_;
  NlgsWorkspace& w_;
  bool avx2_;
  // Written after every sweep by the thread that decides: on a cache line of its own, away from
  // the spans above, which every thread reads.
  alignas(64) Action action_ = Action::kNone;
  double beta_ = 0.0, last_change_ = 0.0;
  bool zero_ = true;  // no direction yet, or restarted
};

}  // namespace cellbreak::dem
