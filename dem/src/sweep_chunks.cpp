#include "sweep_chunks.hpp"

#include "avx2_target.hpp"
#include "cellbreak/dem/sweep_order.hpp"
#include "nlgs_workspace.hpp"
#include "prefetch.hpp"
#include "sweep_ownership.hpp"

namespace cellbreak::dem {

namespace {

// The sweep, inlined into each of the two compiled copies below (avx2_target.hpp).
[[gnu::always_inline]] inline void sweep_records(std::span<Interaction> records,
                                                 std::span<SweepBody> bodies, PartSums& sums,
                                                 double* steps) {
  double change = 0.0, size = 0.0;
  std::int64_t solves = 0;
  for (std::size_t i = 0; i < records.size(); ++i) {
    Interaction& k = records[i];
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
    if (steps != nullptr) {
      steps[2 * i] = d_n;
      steps[2 * i + 1] = d_t;
    }
    change += d_n * d_n + d_t * d_t;
    size += r.r_n * r.r_n + r.r_t * r.r_t;
    ++solves;
  }
  sums = {change, size, solves};
}

CELLBREAK_TARGET_AVX2 void sweep_records_avx2(std::span<Interaction> records,
                                              std::span<SweepBody> bodies, PartSums& sums,
                                              double* steps) {
  sweep_records(records, bodies, sums, steps);
}

void sweep_records_baseline(std::span<Interaction> records, std::span<SweepBody> bodies,
                            PartSums& sums, double* steps) {
  sweep_records(records, bodies, sums, steps);
}

}  // namespace

void gauss_seidel_sweep(std::span<Interaction> records, std::span<SweepBody> bodies, PartSums& sums,
                        double* steps, bool avx2) {
  if (avx2) {
    sweep_records_avx2(records, bodies, sums, steps);
  } else {
    sweep_records_baseline(records, bodies, sums, steps);
  }
}

SweepChunks::SweepChunks(std::span<Interaction> records, std::span<SweepBody> bodies,
                         std::span<const int> part_end, int threads, NlgsAcceleration acceleration,
                         bool avx2, NlgsWorkspace& w)
    : records_(records),
      bodies_(bodies),
      part_end_(part_end),
      parts_(static_cast<int>(part_end.size())),
      threads_(threads),
      avx2_(avx2),
      sums_(static_cast<std::size_t>(parts_) + 1),
      shared_(w.ownership.shared),
      shared_end_(w.ownership.shared_end) {
  find_sweep_ownership(records, part_end, bodies.size(), w.ownership);
  if (acceleration == NlgsAcceleration::kConjugate)
    conjugate_.emplace(records, bodies, part_end, avx2, w);
  job_ = [this](int t) {
    for (int p = t; p < parts_; p += threads_) sweep_chunk(job_part(p, parts_));
  };
}

void SweepChunks::sweep(SweepPool* pool) {
  if (pool != nullptr && parts_ > 1) {
    pool->run(job_);
  } else {
    job_(0);
  }
  sweep_chunk(parts_);
}

void SweepChunks::sweep_chunk(int p) {
  for (int i = shared_end_[p]; i < shared_end_[p + 1]; ++i) {
    prefetch_for_write(&bodies_[static_cast<std::size_t>(shared_[i])]);
  }
  if (conjugate_) conjugate_->before_sweep(p);
  const std::size_t begin = chunk_begin(part_end_, p);
  const std::size_t end = chunk_end(part_end_, p, records_.size());
  gauss_seidel_sweep(records_.subspan(begin, end - begin), bodies_, sums_[p],
                     conjugate_ ? conjugate_->steps(p) : nullptr, avx2_);
}

}  // namespace cellbreak::dem
