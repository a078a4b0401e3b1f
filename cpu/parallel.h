// The CPU reference's threads: one call runs `tasks` numbered jobs on up to `threads` threads
// (the caller's included) and returns when all are done. Which thread takes which job is left to
// the scheduler; callers make every job write its own memory, so the result never depends on it.
#pragma once
#include <functional>

namespace ro {

// The thread count a request means: `requested` if > 0, else every core (at least 1).
int resolve_threads(int requested);

// Runs job(k) for k in [0, tasks), each exactly once, on min(threads, tasks) threads; jobs are
// handed out in increasing k as threads become free. An exception in a job is rethrown here
// once every thread has stopped.
void parallel_for(int threads, int tasks, const std::function<void(int)>& job);

}  // namespace ro
