// parallel_for: an atomic index counter shared by a few std::threads; exceptions and progress kept in index order.
#include "core/thread_pool.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace ff {

int default_jobs() {
  const unsigned n = std::thread::hardware_concurrency();
  return n > 0 ? static_cast<int>(n) : 1;
}

std::size_t worker_count(std::size_t count, int jobs) {
  return std::max<std::size_t>(1, std::min<std::size_t>(count, static_cast<std::size_t>(std::max(jobs, 1))));
}

void parallel_for(std::size_t count, int jobs, const std::function<void(std::size_t)>& body,
                  const std::function<void(std::size_t)>& done) {
  parallel_for_workers(count, jobs, [&body](std::size_t i, std::size_t) { body(i); }, done);
}

void parallel_for_workers(std::size_t count, int jobs, const std::function<void(std::size_t, std::size_t)>& body,
                          const std::function<void(std::size_t)>& done) {
  if (count == 0) return;
  const std::size_t threads = worker_count(count, jobs);
  if (threads <= 1) {
    for (std::size_t i = 0; i < count; ++i) {
      body(i, 0);
      if (done) done(i);
    }
    return;
  }
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::mutex lock;  // guards finished, reported and errors
  std::vector<char> finished(count, 0);
  std::vector<std::exception_ptr> errors(count);
  std::size_t reported = 0;
  const auto worker = [&](std::size_t w) {
    for (;;) {
      if (failed.load()) return;
      const std::size_t i = next.fetch_add(1);
      if (i >= count) return;
      std::exception_ptr error;
      try {
        body(i, w);
      } catch (...) {
        error = std::current_exception();
      }
      const std::lock_guard<std::mutex> guard(lock);
      if (error) {
        errors[i] = error;
        failed.store(true);
        return;
      }
      finished[i] = 1;
      while (reported < count && finished[reported]) {
        if (done) done(reported);
        ++reported;
      }
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(threads - 1);
  for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(worker, t);
  worker(0);
  for (auto& t : pool) t.join();
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace ff
