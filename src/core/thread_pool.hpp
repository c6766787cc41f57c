// Independent loop iterations on a few std::threads, results kept by index so that any thread count gives the same.
#pragma once

#include <cstddef>
#include <functional>

namespace ff {

/// The number of hardware threads (at least 1): the default of the commands' --jobs.
[[nodiscard]] int default_jobs();

/// Runs body(i) for every i in [0, count) on min(jobs, count) threads; jobs <= 1 runs them here, in order.
/// Iterations are handed out in index order; body(i) must write only to its own result slot (per-thread
/// workspaces, no shared mutable state). If iterations throw, the exception of the lowest failing index is
/// rethrown after every thread has stopped (no new iteration starts after a failure): the same one a single
/// thread would throw. done(i), when given, is called in index order, one call at a time, as soon as
/// iterations 0..i have all finished (ordered progress output).
void parallel_for(std::size_t count, int jobs, const std::function<void(std::size_t)>& body,
                  const std::function<void(std::size_t)>& done = {});

/// The threads parallel_for runs `count` iterations on: min(jobs, count), at least 1.
[[nodiscard]] std::size_t worker_count(std::size_t count, int jobs);

/// parallel_for whose body(i, worker) is also told which of the worker_count(count, jobs) threads runs it
/// (0: the calling thread, which runs them all when there is one): the index of a per-thread workspace.
void parallel_for_workers(std::size_t count, int jobs, const std::function<void(std::size_t, std::size_t)>& body,
                          const std::function<void(std::size_t)>& done = {});

}  // namespace ff
