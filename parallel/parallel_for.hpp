// The one parallel loop of the project (drivers and benchmarks): items handed out one at a time
// to a fixed set of worker threads, so uneven items still share the work evenly.
#pragma once

#include <cstdint>
#include <functional>

namespace uam {

/// The number of workers for `threads`: itself if positive, else one per core (at least 1).
int worker_count(int threads);

/// Calls work(item, worker) exactly once for every item in [0, items), on worker_count(threads)
/// threads; `worker` (in [0, worker_count)) lets each worker keep its own tallies. While items
/// remain, progress(done) is called on the calling thread about once a second, if given.
/// Returns when every item is done. Where the system gives fewer threads than asked, the
/// calling thread works too, so every item is still done exactly once.
void parallel_for(std::int64_t items, int threads,
                  const std::function<void(std::int64_t item, int worker)>& work,
                  const std::function<void(std::int64_t done)>& progress = nullptr);

}  // namespace uam
