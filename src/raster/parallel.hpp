// Runs independent tasks on worker threads. Tasks write disjoint outputs, so the result never
// depends on the thread count or on which thread ran which task.
#pragma once

#include <atomic>
#include <functional>
#include <thread>
#include <vector>

namespace phong::raster {

inline int resolve_thread_count(int requested) {
  if (requested > 0) return requested;
  unsigned hw = std::thread::hardware_concurrency();
  return hw == 0 ? 1 : int(hw);
}

// Calls task(i) for i in [0, count) on `threads` threads; on_wait(done) is called on the
// calling thread about every 100 ms while it waits.
void parallel_for(int count, int threads, const std::function<void(int)>& task,
                  const std::function<void(int)>& on_wait = {});

}  // namespace phong::raster
