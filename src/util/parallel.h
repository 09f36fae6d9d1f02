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
