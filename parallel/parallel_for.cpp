#include "parallel/parallel_for.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace uam {

int worker_count(int threads) {
  return threads > 0 ? threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

void parallel_for(std::int64_t items, int threads,
                  const std::function<void(std::int64_t item, int worker)>& work,
                  const std::function<void(std::int64_t done)>& progress) {
  std::atomic<std::int64_t> next{0}, done{0};
  std::mutex m;
  std::condition_variable finished;
  const int wanted = worker_count(threads);
  int running = wanted;
  const auto worker = [&](int w) {
    for (std::int64_t i; (i = next++) < items;) {
      work(i, w);
      ++done;
    }
    std::lock_guard<std::mutex> lock(m);
    if (--running == 0) finished.notify_one();
  };
  std::vector<std::thread> pool;
  int started = 0;
  for (; started < wanted; ++started) {
    try {
      pool.emplace_back(worker, started);
    } catch (const std::system_error&) {  // no more threads (e.g. an address-space limit)
      break;
    }
  }
  if (started < wanted) {
    // The calling thread becomes worker `started`; the ones never started are not waited for.
    {
      std::lock_guard<std::mutex> lock(m);
      running -= wanted - started - 1;
    }
    worker(started);
  }
  {
    std::unique_lock<std::mutex> lock(m);
    while (!finished.wait_for(lock, std::chrono::seconds(1), [&] { return running == 0; })) {
      if (progress) {
        lock.unlock();
        progress(done.load());
        lock.lock();
      }
    }
  }
  for (auto& t : pool) t.join();
}

}  // namespace uam
