#include "cellbreak/dem/sweep_pool.hpp"

namespace cellbreak::dem {

namespace {

// Spin this many times on a flag before sleeping on it: an NLGS iteration is short, a
// sleep/wake is a system call each way. No sched_yield: on a loaded machine a yield can
// give away a whole time slice (milliseconds) while the other thread waits for us.
constexpr int kSpins = 20000;

// One turn of a spin-wait: the CPU's pause hint, so that a spinning thread gives the core's
// execution resources (and, on a hyperthreaded core, its sibling) to the thread doing work.
inline void spin_pause() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

}  // namespace

SweepPool::SweepPool(int threads) {
  for (int t = 1; t < threads; ++t) workers_.emplace_back([this, t] { work(t); });
}

SweepPool::~SweepPool() {
  stop_.store(true, std::memory_order_release);
  generation_.fetch_add(1, std::memory_order_acq_rel);
  generation_.notify_all();
  for (std::thread& w : workers_) w.join();
}

void SweepPool::work(int t) {
  std::uint32_t seen = 0;
  for (;;) {
    int waited = 0;
    std::uint32_t g;
    while ((g = generation_.load(std::memory_order_acquire)) == seen) {
      if (++waited < kSpins) {
        spin_pause();
        continue;
      }
      generation_.wait(seen, std::memory_order_acquire);
    }
    seen = g;
    if (stop_.load(std::memory_order_acquire)) return;
    (*job_)(t);
    if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) pending_.notify_one();
  }
}

void SweepPool::run(const std::function<void(int)>& job) {
  if (workers_.empty()) {
    job(0);
    return;
  }
  job_ = &job;
  pending_.store(static_cast<int>(workers_.size()), std::memory_order_release);
  generation_.fetch_add(1, std::memory_order_acq_rel);
  generation_.notify_all();
  job(0);
  int waited = 0;
  for (int left; (left = pending_.load(std::memory_order_acquire)) != 0;) {
    if (++waited > kSpins) {
      pending_.wait(left, std::memory_order_acquire);
    } else {
      spin_pause();
    }
  }
}

}  // namespace cellbreak::dem
