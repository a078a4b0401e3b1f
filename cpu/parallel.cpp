#include "parallel.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace ro {

int resolve_threads(int requested) {
  if (requested > 0) return requested;
  return std::max(1, int(std::thread::hardware_concurrency()));
}

// Threads are started per call, not kept in a pool: starting and joining one costs tens of
// microseconds (bench_cpu's spawn row), under 1 % of the smallest frame we time, and a pool
// would be state shared by every renderer in the process.
void parallel_for(int threads, int tasks, const std::function<void(int)>& job) {
  const int n = std::min(std::max(threads, 1), tasks);
  if (n <= 1) {
    for (int k = 0; k < tasks; ++k) job(k);
    return;
  }
  std::atomic<int> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto worker = [&] {
    try {
      for (int k = next.fetch_add(1, std::memory_order_relaxed); k < tasks; k = next.fetch_add(1, std::memory_order_relaxed)) job(k);
    } catch (...) {
      const std::lock_guard<std::mutex> lock(error_mutex);
      if (!error) error = std::current_exception();
      next.store(tasks, std::memory_order_relaxed);  // the others stop after their current job
    }
  };
  {
    std::vector<std::jthread> others;
    others.reserve(size_t(n - 1));
    for (int i = 1; i < n; ++i) others.emplace_back(worker);
    worker();
  }  // joined here: thread completion synchronises with the join, so every job's writes are visible
  if (error) std::rethrow_exception(error);
}

}  // namespace ro
