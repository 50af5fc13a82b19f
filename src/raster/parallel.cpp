#include "parallel.hpp"

#include <chrono>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace phong::raster {

namespace {

using Clock = std::chrono::steady_clock;

// How long a waiting thread spins before it blocks: longer than the gap between a frame's
// stages, short enough that an idle pool costs nothing measurable.
constexpr auto kSpinTime = std::chrono::microseconds(500);

void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
  _mm_pause();
#endif
}

// Spins until done() or kSpinTime has passed; returns done().
template <class Done>
bool spin_until(Done&& done) {
  const Clock::time_point until = Clock::now() + kSpinTime;
  for (int i = 1;; ++i) {
    if (done()) return true;
    cpu_relax();
    if (i % 64 == 0 && Clock::now() > until) return done();
  }
}

}  // namespace

WorkerPool::WorkerPool(int threads)
    : threads_(std::max(1, threads)), spin_(threads_ <= resolve_thread_count(0)) {
  // A pool of one runs its tasks inline on the caller.
  for (int t = 1; t < threads_; ++t)
    workers_.emplace_back([this] {
      std::uint64_t seen = 0;
      while (wait_for_run(seen)) {
        seen = generation_.load(std::memory_order_acquire);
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

bool WorkerPool::wait_for_run(std::uint64_t seen) {
  auto ready = [&] { return stop_ || generation_.load(std::memory_order_acquire) != seen; };
  if (!(spin_ && spin_until(ready))) {
    std::unique_lock lock(mutex_);
    wake_.wait(lock, ready);
  }
  return !stop_;
}

void WorkerPool::work() {
  for (int i = next_++; i < count_; i = next_++) {
    (*task_)(i);
    ++done_;
  }
  {
    std::lock_guard lock(mutex_);
    ++workers_through_;
  }
  finished_.notify_all();
}

void WorkerPool::run(int count, const std::function<void(int)>& task,
                     const std::function<void(int)>& on_wait) {
  if (count <= 0) return;
  if (workers_.empty()) {
    for (int i = 0; i < count; ++i) task(i);
    return;
  }
  {
    std::lock_guard lock(mutex_);
    task_ = &task;
    count_ = count;
    next_ = 0;
    done_ = 0;
    workers_through_ = 0;
    generation_.fetch_add(1, std::memory_order_release);
  }
  wake_.notify_all();

  // The caller takes tasks too, reporting progress between them.
  Clock::time_point reported = Clock::now();
  auto report = [&] {
    if (on_wait && Clock::now() - reported >= std::chrono::milliseconds(100)) {
      on_wait(done_);
      reported = Clock::now();
    }
  };
  for (int i = next_++; i < count; i = next_++) {
    task(i);
    ++done_;
    report();
  }
  // Return only once every worker is through this generation, so none can still be reading
  // task_ or next_ when the next run() resets them.
  const int workers = int(workers_.size());
  auto through = [&] { return workers_through_.load() == workers; };
  if (spin_ && spin_until(through)) {
    task_ = nullptr;
    return;
  }
  std::unique_lock lock(mutex_);
  while (!finished_.wait_for(lock, std::chrono::milliseconds(100), through)) {
    if (on_wait) {
      lock.unlock();
      on_wait(done_);
      lock.lock();
    }
  }
  task_ = nullptr;
}

}  // namespace phong::raster
