#include "parallel.hpp"

#include <chrono>
#include <system_error>
#include <utility>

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

// A Range's tasks [front, back) as one 64-bit value, front in the low half.
std::uint64_t range_of(int front, int back) {
  return std::uint64_t(std::uint32_t(front)) | std::uint64_t(std::uint32_t(back)) << 32;
}
int front_of(std::uint64_t range) { return int(std::uint32_t(range)); }
int back_of(std::uint64_t range) { return int(range >> 32); }

// Starts one more thread running body; false when the system gives no more (std::thread throws
// std::system_error). A build without exceptions (WebAssembly) has no such failure to catch.
template <class Body>
bool start_thread(std::vector<std::thread>& threads, Body&& body) {
#if defined(__cpp_exceptions)
  try {
    threads.emplace_back(std::forward<Body>(body));
  } catch (const std::system_error&) {
    return false;
  }
#else
  threads.emplace_back(std::forward<Body>(body));
#endif
  return true;
}

}  // namespace

WorkerPool::WorkerPool(int threads)
    : threads_(std::max(1, threads)),
      spin_(threads_ <= resolve_thread_count(0)),
      ranges_(std::size_t(threads_)) {
  // A pool of one runs its tasks inline on the caller.
  for (int t = 1; t < threads_; ++t) {
    const bool started = start_thread(workers_, [this, t] {
      std::uint64_t seen = 0;
      while (wait_for_run(seen)) {
        seen = generation_.load(std::memory_order_acquire);
        work(t, [] {});
        {
          std::lock_guard lock(mutex_);
          ++workers_through_;
        }
        finished_.notify_all();
      }
    });
    if (!started) {
      // The system gives no more threads (a limit on processes or on address space): the pool
      // works with those that started, the caller among them. The workers read the count only
      // in a run, which no run has published yet; the images do not depend on it.
      threads_ = t;
      spin_ = threads_ <= resolve_thread_count(0);
      break;
    }
  }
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

int WorkerPool::take_own(int t) {
  std::atomic<std::uint64_t>& range = ranges_[std::size_t(t)].front_back;
  std::uint64_t r = range.load(std::memory_order_relaxed);
  while (front_of(r) < back_of(r))
    if (range.compare_exchange_weak(r, range_of(front_of(r) + 1, back_of(r)),
                                    std::memory_order_relaxed))
      return front_of(r);
  return -1;
}

int WorkerPool::take_other(int t) {
  for (int k = 1; k < threads_; ++k) {
    std::atomic<std::uint64_t>& range = ranges_[std::size_t((t + k) % threads_)].front_back;
    std::uint64_t r = range.load(std::memory_order_relaxed);
    while (front_of(r) < back_of(r))
      if (range.compare_exchange_weak(r, range_of(front_of(r), back_of(r) - 1),
                                      std::memory_order_relaxed))
        return back_of(r) - 1;
  }
  return -1;
}

template <class OnTask>
void WorkerPool::work(int t, OnTask&& on_task) {
  while (!abandoned_.load(std::memory_order_relaxed)) {
    int i = take_own(t);
    if (i < 0) i = take_other(t);
    if (i < 0) return;
    (*task_)(i);
    ++done_;
    on_task();
  }
}

bool WorkerPool::run(int count, const std::function<void(int)>& task,
                     const std::function<bool(int)>& on_wait) {
  if (count <= 0) return true;
  constexpr auto kWaitReport = std::chrono::milliseconds(20);
  if (workers_.empty()) {
    Clock::time_point reported = Clock::now();
    for (int i = 0; i < count; ++i) {
      if (on_wait && Clock::now() - reported >= kWaitReport) {
        if (!on_wait(i)) return false;
        reported = Clock::now();
      }
      task(i);
    }
    return true;
  }
  {
    std::lock_guard lock(mutex_);
    task_ = &task;
    for (int t = 0; t < threads_; ++t)
      ranges_[std::size_t(t)].front_back.store(
          range_of(int(std::int64_t(count) * t / threads_),
                   int(std::int64_t(count) * (t + 1) / threads_)),
          std::memory_order_relaxed);
    done_ = 0;
    workers_through_ = 0;
    abandoned_ = false;
    generation_.fetch_add(1, std::memory_order_release);
  }
  wake_.notify_all();

  // The caller takes tasks too, reporting progress between them.
  Clock::time_point reported = Clock::now();
  auto report = [&] {
    if (on_wait && Clock::now() - reported >= kWaitReport) {
      if (!on_wait(done_)) abandoned_ = true;
      reported = Clock::now();
    }
  };
  work(0, report);
  // Return only once every worker is through this generation, so none can still be reading
  // task_ or the ranges when the next run() resets them.
  const int workers = int(workers_.size());
  auto through = [&] { return workers_through_.load() == workers; };
  if (!(spin_ && spin_until(through))) {
    std::unique_lock lock(mutex_);
    while (!finished_.wait_for(lock, kWaitReport, through)) {
      if (on_wait) {
        lock.unlock();
        if (!on_wait(done_)) abandoned_ = true;
        lock.lock();
      }
    }
  }
  task_ = nullptr;
  return done_ == count;
}

}  // namespace phong::raster
