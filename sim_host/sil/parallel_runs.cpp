#include "sim_host/sil/parallel_runs.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace twip::sim {

unsigned parallel_threads(int threads) {
  return threads > 0 ? static_cast<unsigned>(threads) : std::max(1u, std::thread::hardware_concurrency());
}

void run_parallel(std::size_t count, int threads, const std::function<void(std::size_t)>& job,
                  const std::function<void(std::size_t)>& done) {
  std::vector<std::exception_ptr> errors(count);
  std::atomic<std::size_t> next{0};
  std::mutex done_mutex;
  auto worker = [&] {
    for (std::size_t j = next++; j < count; j = next++) {
      try {
        job(j);
      } catch (...) {
        errors[j] = std::current_exception();
      }
      if (done) {
        const std::lock_guard<std::mutex> lock(done_mutex);
        done(j);
      }
    }
  };
  const std::size_t n = std::min<std::size_t>(count, parallel_threads(threads));
  {
    std::vector<std::jthread> pool;
    for (std::size_t t = 1; t < n; ++t) pool.emplace_back(worker);
    worker();
  }
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace twip::sim
