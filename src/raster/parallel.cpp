#include "parallel.hpp"

#include <chrono>
#include <condition_variable>
#include <mutex>

namespace phong::raster {

void parallel_for(int count, int threads, const std::function<void(int)>& task,
                  const std::function<void(int)>& on_wait) {
  if (count <= 0) return;
  threads = std::max(1, std::min(threads, count));
  std::atomic<int> next{0}, done{0};
  std::mutex mutex;
  std::condition_variable finished;
  auto work = [&] {
    for (int i = next++; i < count; i = next++) {
      task(i);
      if (++done == count) {
        std::lock_guard lock(mutex);
        finished.notify_all();
      }
    }
  };
  if (threads == 1 && !on_wait) {
    work();
    return;
  }
  std::vector<std::jthread> workers;
  workers.reserve(threads);
  for (int t = 0; t < threads; ++t) workers.emplace_back(work);
  std::unique_lock lock(mutex);
  while (!finished.wait_for(lock, std::chrono::milliseconds(100), [&] { return done == count; }))
    if (on_wait) on_wait(done);
}

}  // namespace phong::raster
