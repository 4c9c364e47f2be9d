#include "conjugate_sweeps.hpp"

#include "avx2_target.hpp"
#include "cellbreak/dem/sweep_order.hpp"
#include "nlgs_workspace.hpp"

namespace cellbreak::dem {

namespace {

// A sweep whose squared impulse change exceeds this factor times the last one's restarts the
// conjugate direction. Silcowitz, Niebe and Erleben restart at 1 (a growing change means the
// direction no longer helps); in the steps of a run the change also grows a little when a
// point changes regime. Tolerating 20 % took 0.61x (N0 = 400, eta = 4) and 0.72x (eta = 1)
// the iterations of the runs; on three dumps 1.2 to 1.3 came within 10 % of the fewest
// sweeps, 1 and 1.5 or more took up to 1.5x (docs/measurements.md, "conjugate sweeps").
constexpr double kConjugateRestartRatio = 1.2;

// Doubles left unused between two chunks' stretches of the per-record arrays: a page. The
// hardware prefetcher runs several lines ahead of a stream but stops at a page boundary; with
// one line between the stretches the thread that swept part 0 fetched the first lines of part
// 1's stretch at the end of each sweep, and part 1's thread then waited for each of them to
// come back (docs/measurements.md, "a page between the parts").
constexpr std::size_t kChunkGap = 4096 / sizeof(double);

}  // namespace

ConjugateSweeps::ConjugateSweeps(std::span<Interaction> records, std::span<SweepBody> bodies,
                                 std::span<const int> part_end, bool avx2, NlgsWorkspace& w)
    : records_(records), bodies_(bodies), part_end_(part_end), w_(w), avx2_(avx2) {
  const std::size_t padded = 2 * records.size() + kChunkGap * (part_end.size() + 1);
  w.steps.resize(padded);
  w.direction.resize(padded);
  w.conjugate_bodies.resize(bodies.size());
}

double* ConjugateSweeps::steps(int c) {
  return w_.steps.data() + offset(c);
}

void ConjugateSweeps::before_sweep(int c) {
  if (avx2_) {
    before_sweep_avx2(c);
  } else {
    before_sweep_baseline(c);
  }
}

CELLBREAK_TARGET_AVX2 void ConjugateSweeps::before_sweep_avx2(int c) {
  move_chunk(c);
}

void ConjugateSweeps::before_sweep_baseline(int c) {
  move_chunk(c);
}

// Inlined into each of the two compiled copies above (avx2_target.hpp).
[[gnu::always_inline]] inline void ConjugateSweeps::move_chunk(int c) {
  const std::span<Interaction> records = chunk(c);
  double* p = w_.direction.data() + offset(c);
  const double* g = w_.steps.data() + offset(c);
  const SweepOwnership& o = w_.ownership;
  const int* begin = o.owned.data() + o.owned_end[c];
  const int* end = o.owned.data() + o.owned_end[c + 1];
  switch (action_) {
    case Action::kNone:
      break;
    case Action::kStart:  // the direction is the last sweep's change
      for (std::size_t i = 0; i < records.size(); ++i) {
        p[2 * i] = g[2 * i];
        p[2 * i + 1] = g[2 * i + 1];
      }
      for (const int* s = begin; s != end; ++s) {
        const SweepBody& b = bodies_[*s];
        double* q = w_.conjugate_bodies[*s].direction;
        const double* v = w_.conjugate_bodies[*s].noted;
        q[0] = b.vx - v[0];
        q[1] = b.vy - v[1];
        q[2] = b.omega - v[2];
      }
      break;
    case Action::kMove:
      for (std::size_t i = 0; i < records.size(); ++i) {
        Interaction& k = records[i];
        if (!k.active) continue;
        const double m_n = beta_ * p[2 * i], m_t = beta_ * p[2 * i + 1];
        k.r_n += m_n;
        k.r_t += m_t;
        p[2 * i] = m_n + g[2 * i];
        p[2 * i + 1] = m_t + g[2 * i + 1];
      }
      for (const int* s = begin; s != end; ++s) {
        SweepBody& b = bodies_[*s];
        double* q = w_.conjugate_bodies[*s].direction;
        const double* v = w_.conjugate_bodies[*s].noted;
        const double changed[3] = {b.vx - v[0], b.vy - v[1], b.omega - v[2]};
        const double m[3] = {beta_ * q[0], beta_ * q[1], beta_ * q[2]};
        b.vx += m[0];
        b.vy += m[1];
        b.omega += m[2];
        for (int j = 0; j < 3; ++j) q[j] = m[j] + changed[j];
      }
      break;
  }
  for (const int* s = begin; s != end; ++s) {
    const SweepBody& b = bodies_[*s];
    double* v = w_.conjugate_bodies[*s].noted;
    v[0] = b.vx;
    v[1] = b.vy;
    v[2] = b.omega;
  }
}

bool ConjugateSweeps::decide(int it, double change) {
  const double ratio = it > 1 ? change / last_change_ : 0.0;
  last_change_ = change;
  if (it == 1 || zero_) {
    action_ = ratio > kConjugateRestartRatio ? Action::kNone : Action::kStart;
    zero_ = action_ == Action::kNone;
    return action_ == Action::kNone;
  }
  if (ratio > kConjugateRestartRatio) {
    action_ = Action::kNone;
    zero_ = true;
    return true;
  }
  action_ = Action::kMove;
  beta_ = ratio;
  return false;
}

std::size_t ConjugateSweeps::offset(int c) const {
  return 2 * first(c) + kChunkGap * static_cast<std::size_t>(c);
}

std::size_t ConjugateSweeps::first(int c) const {
  return chunk_begin(part_end_, c);
}

std::span<Interaction> ConjugateSweeps::chunk(int c) const {
  return records_.subspan(first(c), chunk_end(part_end_, c, records_.size()) - first(c));
}

}  // namespace cellbreak::dem
