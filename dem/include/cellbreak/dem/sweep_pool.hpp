// A fixed set of worker threads that run one job on every thread and return when all are
// done: the parallel half of the NLGS sweep (each thread sweeps its own independent parts
// of the interaction records). Threads spin briefly while waiting (an NLGS iteration is
// tens of microseconds) and then sleep on an atomic wait, so an idle pool costs no CPU.
// With one thread, run() just calls the job on the caller's thread. It pays only with a
// free core per thread: on an oversubscribed machine every iteration waits for a thread
// that has been descheduled (docs/measurements.md, "two threads").
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <thread>
#include <vector>

namespace cellbreak::dem {

class SweepPool {
 public:
  explicit SweepPool(int threads);
  ~SweepPool();
  SweepPool(const SweepPool&) = delete;
  SweepPool& operator=(const SweepPool&) = delete;

  int threads() const { return static_cast<int>(workers_.size()) + 1; }
  // Calls job(t) for t = 0 .. threads() - 1 (t = 0 on the calling thread), concurrently.
  void run(const std::function<void(int)>& job);

 private:
  void work(int t);

  std::vector<std::thread> workers_;
  std::atomic<std::uint32_t> generation_{0};  // 32 bits: a futex word
  std::atomic<int> pending_{0};               // workers still running the current job
  std::atomic<bool> stop_{false};
  const std::function<void(int)>* job_ = nullptr;
};

}  // namespace cellbreak::dem
