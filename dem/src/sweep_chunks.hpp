// One NLGS solve's Gauss-Seidel sweep over the records as the sweep's independent parts and its
// serial tail: each chunk's residual sums on a cache line of its own, the conjugate sweeps'
// state, and the job each thread of a SweepPool runs (the parts concurrently, then the tail on
// the calling thread). solve_nlgs (nlgs.hpp) builds one per solve and calls sweep() once per
// iteration; the Anderson mixing's phases use job_part() to run each part on the thread that
// sweeps it. What two threads pay for, and how this arrangement keeps it small, is the comment
// on SweepChunks below (figures: docs/measurements.md, "the two-thread sweep").
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "cellbreak/dem/interaction.hpp"
#include "cellbreak/dem/nlgs.hpp"
#include "cellbreak/dem/sweep_pool.hpp"
#include "conjugate_sweeps.hpp"

namespace cellbreak::dem {

// Residual sums of one part over one sweep, on its own cache line.
struct alignas(64) PartSums {
  double change = 0.0;
  double size = 0.0;
  std::int64_t solves = 0;
};

// One Gauss-Seidel sweep of `records` in order; `steps` (two per record, null: not kept)
// receives each record's impulse change, the direction of the conjugate sweeps. `avx2`: run the
// copy compiled for AVX2 (the caller has checked that the CPU has it; the same bits either way).
void gauss_seidel_sweep(std::span<Interaction> records, std::span<SweepBody> bodies, PartSums& sums,
                        double* steps, bool avx2);

// The part that the j-th job of the sweep's threads works on (thread t takes jobs t, t + T,
// ...): the calling thread, t = 0, takes the last part and then sweeps the tail; the measured
// reason is in SweepChunks below. The mixing's phases use the same map, so that a part's records
// and bodies stay on the core that sweeps them.
inline int job_part(int j, int parts) {
  return parts - 1 - j;
}

// One solve's sweep: the records as the parts and the tail, their residual sums, the conjugate
// sweeps' state and the job each thread runs. Kept where it was built (the job holds `this`).
//
// What two threads pay for is the bodies the tail shares with the parts: each sweep moves them
// from the core that swept a part to the one that sweeps the tail and back (19 bodies at
// N0 = 400, eta = 4), and a cache line's crossing costs tens of local solves, more where
// the two cores are placed far apart. Four things cut that: a body is one
// cache line (SweepBody is aligned), so that bodies of two chunks never share one; each chunk
// first fetches, all at once and for writing, the bodies it shares with another chunk, instead
// of meeting them one by one inside the sweep; a page of empty slots follows each part's bodies
// and each chunk's stretch of the conjugate sweeps' per-record arrays, since the hardware
// prefetcher running ahead of one thread's stream would otherwise take the first lines of the
// next part's from the other core (sweep_layout.hpp); and the calling thread sweeps the last part,
// then the tail (job_part), measured faster than the first part on it before those pages, very
// likely for the same reason: the tail's records follow the last part's in memory.
class alignas(64) SweepChunks {
 public:
  SweepChunks(std::span<Interaction> records, std::span<SweepBody> bodies,
              std::span<const int> part_end, int threads, NlgsAcceleration acceleration, bool avx2,
              NlgsWorkspace& w);
  SweepChunks(const SweepChunks&) = delete;
  SweepChunks& operator=(const SweepChunks&) = delete;

  // One sweep: the parts (concurrently on the pool's threads; null: on this one), then the tail.
  void sweep(SweepPool* pool);
  // Per chunk, the parts' then the tail's: add them in this order, for any thread count.
  std::span<const PartSums> sums() const { return sums_; }
  ConjugateSweeps* conjugate() { return conjugate_ ? &*conjugate_ : nullptr; }

 private:
  void sweep_chunk(int p);

  std::span<Interaction> records_;
  std::span<SweepBody> bodies_;
  std::span<const int> part_end_;
  int parts_, threads_;
  bool avx2_;  // the sweep's and the conjugate move's AVX2 copies
  std::vector<PartSums> sums_;
  // The body slots each chunk shares with another (SweepOwnership, in the workspace, found by the
  // constructor).
  const std::vector<int>&shared_, &shared_end_;
  std::optional<ConjugateSweeps> conjugate_;
  std::function<void(int)> job_;
};

}  // namespace cellbreak::dem
