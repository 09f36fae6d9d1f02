#pragma once
// The one way to run a loop on OpenMP threads. An exception must not leave
// an OpenMP region (it would end the program), so every parallel loop goes
// through ParallelFor, which carries the first exception out and rethrows it
// on the calling thread.
#include <omp.h>

#include <atomic>
#include <exception>
#include <mutex>

namespace grasptune {

// Runs body(i) for every i in [0, n) on `threads` OpenMP threads (0 or less:
// omp_get_max_threads()), handing out one index at a time (dynamic schedule),
// so the result must not depend on which thread runs which index. The first
// exception thrown by any iteration is kept; iterations not yet started are
// then skipped, and after the loop it is rethrown as it was thrown (type and
// message intact). With one thread or one index the loop runs on the calling
// thread without starting a team.
// For its scope, the calling thread's OpenMP limit (omp_get_max_threads) is
// `threads` when it is positive (0 or less: left as it is). The loops inside
// that ask omp_get_max_threads for their count (the networks' blocked losses,
// the PCA, ParallelFor with 0 threads), on this thread or in the teams it
// starts, then run on at most that many threads: without it, a run asked for
// one thread still started a team of every core for each network evaluation.
// The limit is per thread, so no other thread is affected.
class OmpThreadLimit {
 public:
  explicit OmpThreadLimit(int threads) : saved_(omp_get_max_threads()), set_(threads > 0 && threads != saved_) {
    if (set_) omp_set_num_threads(threads);
  }
  ~OmpThreadLimit() {
    if (set_) omp_set_num_threads(saved_);
  }
  OmpThreadLimit(const OmpThreadLimit&) = delete;
  OmpThreadLimit& operator=(const OmpThreadLimit&) = delete;

 private:
  int saved_;
  bool set_;
};

template <typename Body>
void ParallelFor(long n, int threads, const Body& body) {
  if (n <= 0) return;
  const int nt = threads > 0 ? threads : omp_get_max_threads();
  std::exception_ptr first;
  std::mutex mu;
  std::atomic<bool> failed{false};
#pragma omp parallel for schedule(dynamic, 1) num_threads(nt) if (nt > 1 && n > 1)
  for (long i = 0; i < n; ++i) {
    if (failed.load(std::memory_order_relaxed)) continue;
    try {
      body(i);
    } catch (...) {
      std::lock_guard<std::mutex> lock(mu);
      if (!first) first = std::current_exception();
      failed.store(true, std::memory_order_relaxed);
    }
  }
  if (first) std::rethrow_exception(first);
}

}  // namespace grasptune
