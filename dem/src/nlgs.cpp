#include "cellbreak/dem/nlgs.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>

#include "avx2_target.hpp"
#include "cellbreak/dem/anderson_mixing.hpp"
#include "cellbreak/dem/sweep_order.hpp"
#include "cellbreak/dem/sweep_pool.hpp"
#include "cellbreak/meshes/error.hpp"
#include "conjugate_sweeps.hpp"
#include "nlgs_workspace.hpp"
#include "sweep_chunks.hpp"

namespace cellbreak::dem {

const char* to_string(NlgsAcceleration acceleration) {
  switch (acceleration) {
    case NlgsAcceleration::kNone:
      return "none";
    case NlgsAcceleration::kAnderson:
      return "anderson";
    case NlgsAcceleration::kConjugate:
      break;
  }
  return "conjugate";
}

std::optional<NlgsAcceleration> nlgs_acceleration_named(std::string_view name) {
  for (const NlgsAcceleration a :
       {NlgsAcceleration::kNone, NlgsAcceleration::kAnderson, NlgsAcceleration::kConjugate}) {
    if (name == to_string(a)) return a;
  }
  return std::nullopt;
}

NlgsAcceleration nlgs_acceleration_from_string(std::string_view name, const std::string& source) {
  if (const auto a = nlgs_acceleration_named(name)) return *a;
  throw InputError(source + ": unknown NLGS acceleration '" + std::string(name) +
                   "' (none, anderson, conjugate)");
}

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
  double w00 = 0.0, w01 = 0.0, w11 = 0.0;
  auto add = [&](int i, double kn, double kt) {
    const double mx = bodies.inv_mass_x[i], my = bodies.inv_mass_y[i];
    const double mi = bodies.inv_inertia[i];
    w00 += mx * k.nx * k.nx + my * k.ny * k.ny + mi * kn * kn;
    w01 += mx * k.nx * tx + my * k.ny * ty + mi * kn * kt;
    w11 += mx * tx * tx + my * ty * ty + mi * kt * kt;
  };
  add(k.a, k.ka_n, k.ka_t);
  add(k.b, k.kb_n, k.kb_t);
  k.w = make_local_block(w00, w01, w11);
}

namespace {

// Sweeps between two Anderson steps: a mix costs about two sweeps (the history's dot
// products, the velocities rebuilt from the impulses), and mixing the map of five sweeps
// took about as many sweeps as mixing after every one on the stalled steps measured, at 1.6x
// less time per sweep (docs/measurements.md, "Anderson mixing").
constexpr int kMixEvery = 5;
// A mix after which the residual is more than this factor above the smallest since the
// mixing started is undone in effect: the history restarts from the sweep's iterate.
constexpr double kRestartGrowth = 2.0;

// The records as the sweep's parts followed by its tail. The mixing works on chunks of them:
// with more than one part, chunk p < P is part p (run on the thread that sweeps it, so its
// records and bodies stay in that core's cache) and chunk P the tail, on the calling thread
// after the parts; with one part, a single chunk of all records (the order of a serial mix).
// The chunking depends on the parts only, never on the threads.
class MixingChunks {
 public:
  MixingChunks(std::span<Interaction> records, std::span<const int> part_end, SweepPool* pool)
      : records_(records),
        part_end_(part_end),
        parallel_(part_end.size() > 1 ? static_cast<int>(part_end.size()) : 0),
        pool_(parallel_ > 0 && pool != nullptr ? pool : nullptr),
        threads_(pool_ != nullptr ? pool_->threads() : 1) {}

  int count() const { return parallel_ + 1; }
  std::size_t begin(int c) const { return parallel_ == 0 ? 0 : chunk_begin(part_end_, c); }
  std::size_t end(int c) const {
    return parallel_ == 0 ? records_.size() : chunk_end(part_end_, c, records_.size());
  }
  std::span<Interaction> records(int c) const {
    return records_.subspan(begin(c), end(c) - begin(c));
  }
  // work(c) on every chunk: the parts concurrently, then the tail. `per_thread` is built once
  // by the caller from `work` (thread t takes jobs t, t + T, ...; job_part): see thread_job().
  void run(const std::function<void(int)>& per_thread, const std::function<void(int)>& work) const {
    if (parallel_ > 0) {
      if (pool_ != nullptr) {
        pool_->run(per_thread);
      } else {
        per_thread(0);
      }
    }
    work(parallel_);
  }
  std::function<void(int)> thread_job(const std::function<void(int)>& work) const {
    return [this, &work](int t) {
      for (int p = t; p < parallel_; p += threads_) work(job_part(p, parallel_));
    };
  }

 private:
  std::span<Interaction> records_;
  std::span<const int> part_end_;
  int parallel_;  // chunks worked on concurrently (the parts), 0 with one part
  SweepPool* pool_;
  int threads_;
};

// The Anderson step of the NLGS: the impulses of the records as one vector, mixed after every
// kMixEvery sweeps; the body velocities are then set to those of the mixed impulses, from the state
// at which the mixing started (velocities are affine in the impulses). Each phase runs chunk by
// chunk (MixingChunks); a body is restored by the chunk that owns it, the part whose records touch
// it (the tail for the platens and for cells touched only by tail records).
class ImpulseMixing {
 public:
  ImpulseMixing(std::span<Interaction> records, std::span<SweepBody> bodies,
                std::span<const int> part_end, int depth, SweepPool* pool, NlgsWorkspace& storage)
      : chunks_(records, part_end, pool),
        bodies_(bodies),
        mixer_(storage.mixer),
        owner_(storage.ownership.owner),
        base_bodies_(storage.base_bodies),
        base_r_(storage.base_r),
        x_(storage.x),
        g_(storage.g),
        work_([this](int c) { work(c); }),
        per_thread_(chunks_.thread_job(work_)) {
    mixer_.reshape(depth, 2 * records.size(), chunks_.count());
    base_bodies_.resize(bodies.size());
    base_r_.resize(2 * records.size());
    x_.resize(2 * records.size());
    g_.resize(2 * records.size());
    run(Phase::start);
  }
  // The jobs hold `this`: the object stays where it was built.
  ImpulseMixing(const ImpulseMixing&) = delete;
  ImpulseMixing& operator=(const ImpulseMixing&) = delete;

  // After a sweep: mixes, and writes the next iterate into the records and bodies.
  bool step() {
    run(Phase::accumulate);
    const bool mixed = mixer_.solve();
    if (mixed) run(Phase::correct);
    x_.swap(g_);
    return mixed;
  }

  // A sweep that made the residual grow: forget the history, keep the sweep's iterate.
  void restart() {
    mixer_.reset();
    run(Phase::restart);
  }

 private:
  enum class Phase { start, accumulate, correct, restart };

  void run(Phase phase) {
    phase_ = phase;
    chunks_.run(per_thread_, work_);
  }

  void work(int c) {
    const std::span<Interaction> records = chunks_.records(c);
    const std::size_t first = chunks_.begin(c);
    const std::size_t begin = 2 * first, end = 2 * chunks_.end(c);
    switch (phase_) {
      case Phase::start:
        for_owned(c, records, [&](int s) { base_bodies_[s] = bodies_[s]; });
        gather(records, first, base_r_);
        std::copy(base_r_.begin() + begin, base_r_.begin() + end, x_.begin() + begin);
        break;
      case Phase::accumulate:
        gather(records, first, g_);
        mixer_.accumulate(c, begin, end, x_, g_);
        break;
      case Phase::correct:
        mixer_.correct(begin, end, g_);
        for_owned(c, records, [&](int s) { bodies_[s] = base_bodies_[s]; });
        for (std::size_t k = 0; k < records.size(); ++k) {
          Interaction& q = records[k];
          if (!q.active) continue;
          const std::size_t i = 2 * (first + k);
          q.r_n = g_[i];
          q.r_t = g_[i + 1];
          apply_impulse(q, q.r_n - base_r_[i], q.r_t - base_r_[i + 1], bodies_);
        }
        break;
      case Phase::restart:
        gather(records, first, x_);
        break;
    }
  }

  // f(slot) for each body of the chunk's records that the chunk owns (some more than once):
  // with more than one chunk, chunk c is the sweep's chunk c and owns what the sweep's
  // ownership gives it; a single chunk, all records, owns every body they touch.
  template <class F>
  void for_owned(int c, std::span<const Interaction> records, F&& f) const {
    const bool all = chunks_.count() == 1;
    for (const Interaction& q : records) {
      if (all || owner_[q.sa] == c) f(q.sa);
      if (all || owner_[q.sb] == c) f(q.sb);
    }
  }

  static void gather(std::span<const Interaction> records, std::size_t first,
                     std::vector<double>& r) {
    for (std::size_t k = 0; k < records.size(); ++k) {
      r[2 * (first + k)] = records[k].r_n;
      r[2 * (first + k) + 1] = records[k].r_t;
    }
  }

  MixingChunks chunks_;
  std::span<SweepBody> bodies_;
  // In the caller's workspace (NlgsWorkspace), kept from one step to the next.
  AndersonMixer& mixer_;
  const std::vector<int>& owner_;  // per body slot: the sweep's chunk that restores it
  std::vector<SweepBody>& base_bodies_;
  std::vector<double>& base_r_;
  std::vector<double>&x_, &g_;  // the iterate a sweep started from, where it ended
  Phase phase_ = Phase::start;
  std::function<void(int)> work_, per_thread_;
};

}  // namespace

NlgsStats solve_nlgs(std::span<Interaction> interactions, std::span<SweepBody> bodies,
                     std::span<const int> part_end, const NlgsSettings& settings, SweepPool* pool,
                     NlgsWorkspace* workspace) {
  NlgsStats stats;
  std::optional<NlgsWorkspace> own_workspace;
  if (workspace == nullptr) workspace = &own_workspace.emplace();
  const int threads = pool != nullptr ? pool->threads() : 1;
  const bool mix =
      settings.acceleration == NlgsAcceleration::kAnderson && settings.anderson_depth > 0;
  const bool avx2 = !settings.baseline_instructions && cpu_has_avx2();
  SweepChunks chunks(interactions, bodies, part_end, threads, settings.acceleration, avx2,
                     *workspace);
  std::optional<ImpulseMixing> mixing;
  double best_mixed_residual = std::numeric_limits<double>::infinity();
  for (int it = 1; it <= settings.max_iterations; ++it) {
    chunks.sweep(pool);
    double change = 0.0, size = 0.0;
    for (const PartSums& s : chunks.sums()) {  // fixed order: the same sums for any thread count
      change += s.change;
      size += s.size;
      stats.local_solves += s.solves;
    }
    stats.iterations = it;
    stats.residual = relative_impulse_change(change, size);
    if (stats.residual <= settings.tolerance) {
      stats.converged = true;
      break;
    }
    if (ConjugateSweeps* conjugate = chunks.conjugate()) {
      // The step ends on a sweep: the move decided here is made by the next sweep's chunks.
      if (conjugate->decide(it, change)) ++stats.conjugate_restarts;
      continue;
    }
    // Mix every kMixEvery sweeps from anderson_start on, never after the last sweep: the
    // step ends on a sweep, and so its impulses satisfy the laws.
    if (!mix || it < settings.anderson_start || (it - settings.anderson_start) % kMixEvery != 0 ||
        it == settings.max_iterations) {
      continue;
    }
    if (!mixing) {  // the first pair of the history starts here
      mixing.emplace(interactions, bodies, part_end, settings.anderson_depth, pool, *workspace);
      best_mixed_residual = stats.residual;
      continue;
    }
    if (stats.residual > kRestartGrowth * best_mixed_residual) {  // the last mix made it worse
      mixing->restart();
      best_mixed_residual = stats.residual;
      continue;
    }
    best_mixed_residual = std::min(best_mixed_residual, stats.residual);
    if (mixing->step()) ++stats.mixed_iterations;
  }
  return stats;
}

std::vector<SweepBody> sweep_bodies(const Bodies& b) {
  std::vector<SweepBody> out(b.size());
  for (int i = 0; i < b.size(); ++i) {
    out[i] = {b.vx[i], b.vy[i], b.omega[i], b.inv_mass_x[i], b.inv_mass_y[i], b.inv_inertia[i]};
  }
  return out;
}

void copy_velocities(std::span<const SweepBody> from, Bodies& b) {
  for (int i = 0; i < b.size(); ++i) {
    b.vx[i] = from[i].vx;
    b.vy[i] = from[i].vy;
    b.omega[i] = from[i].omega;
  }
}

NlgsStats solve_nlgs(std::span<Interaction> interactions, Bodies& bodies,
                     const NlgsSettings& settings) {
  for (Interaction& k : interactions) {
    k.sa = k.a;
    k.sb = k.b;
  }
  std::vector<SweepBody> sb = sweep_bodies(bodies);
  const NlgsStats stats = solve_nlgs(interactions, sb, {}, settings, nullptr);
  copy_velocities(sb, bodies);
  return stats;
}

}  // namespace cellbreak::dem
