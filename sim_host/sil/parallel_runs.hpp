#pragma once
// Independent jobs 0..count-1 spread over a pool of threads (the study's runs, the sweep's
// cases). A job writes only its own slot of the caller's results, so what is computed never
// depends on the thread count or timing; `done` is called after each job, serialised, in
// completion order (for progress lines). A job's exception is kept, and the first one in job
// order is rethrown once every job has ended.

#include <cstddef>
#include <functional>

namespace twip::sim {

// threads <= 0: one per core (std::thread::hardware_concurrency), never more than count.
void run_parallel(std::size_t count, int threads, const std::function<void(std::size_t job)>& job,
                  const std::function<void(std::size_t job)>& done = {});

// The thread count run_parallel uses for `threads` (<= 0: one per core).
unsigned parallel_threads(int threads);

}  // namespace twip::sim
