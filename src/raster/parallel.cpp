#include "parallel.hpp"

#include <chrono>

namespace phong::raster {

WorkerPool::WorkerPool(int threads) : threads_(std::max(1, threads)) {
  // The caller only waits (and reports progress) while threads_ workers run the tasks; a pool of
  // one runs them inline on the caller instead.
  if (threads_ == 1) return;
  for (int t = 0; t < threads_; ++t)
    workers_.emplace_back([this] {
      std::uint64_t seen = 0;
      while (true) {
        {
          std::unique_lock lock(mutex_);
          wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
          if (stop_) return;
          seen = generation_;
        }
        work();
      }
    });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void WorkerPool::work() {
  for (int i = next_++; i < count_; i = next_++) {
    (*task_)(i);
    ++done_;
  }
  std::lock_guard lock(mutex_);
  ++workers_through_;
  finished_.notify_all();
}

void WorkerPool::run(int count, const std::function<void(int)>& task,
                     const std::function<void(int)>& on_wait) {
  if (count <= 0) return;
  if (workers_.empty()) {
    for (int i = 0; i < count; ++i) task(i);
    return;
  }
  std::unique_lock lock(mutex_);
  task_ = &task;
  count_ = count;
  next_ = 0;
  done_ = 0;
  workers_through_ = 0;
  ++generation_;
  wake_.notify_all();
  // Return only once every worker is through this generation, so none can still be reading
  // task_ or next_ when the next run() resets them.
  const int workers = int(workers_.size());
  while (!finished_.wait_for(lock, std::chrono::milliseconds(100),
                             [&] { return workers_through_ == workers; })) {
    if (on_wait) {
      lock.unlock();
      on_wait(done_);
      lock.lock();
    }
  }
  task_ = nullptr;
}

}  // namespace phong::raster
