// Worker threads that stay alive between frames and run independent tasks. Tasks write disjoint
// outputs, so the result never depends on the thread count or on which thread ran which task.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace phong::raster {

inline int resolve_thread_count(int requested) {
  if (requested > 0) return requested;
  unsigned hw = std::thread::hardware_concurrency();
  return hw == 0 ? 1 : int(hw);
}

// threads - 1 worker threads and the caller share each run's tasks. Between runs a worker spins
// for a short while before it sleeps: on this project's VM a sleeping thread takes 100 us or
// more to wake (its virtual CPU halts), and a frame's stages follow each other closely.
//
// A run's tasks are dealt in contiguous ranges, one per thread (the caller is thread 0): a
// thread takes its own range from the front, then, when that is done, the others' last tasks
// from the back. So each thread does about the same part of every stage in every frame: the
// setup of a range of triangles reads the vertices the same core transformed (a mesh's
// triangles mostly use vertices of nearby numbers), and a stage rewrites buffers the same core
// wrote the frame before, not lines the other core holds. Taken from one shared counter, the
// tasks went to either thread in turn, and the geometry stages on two threads were at times no
// faster than on one (see commit f8034df).
class WorkerPool {
 public:
  explicit WorkerPool(int threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int threads() const { return threads_; }

  // Calls task(i) for i in [0, count) and returns when all are done; on_wait(done) is called
  // on the calling thread about every 20 ms meanwhile (between the tasks it runs itself). When
  // on_wait returns false no more tasks are started: run returns once those under way are done,
  // false when some were never run.
  bool run(int count, const std::function<void(int)>& task,
           const std::function<bool(int)>& on_wait = {});

 private:
  // Thread t's share of the current run: its own range, then what it can take of the others'.
  // on_task() is called after each task.
  template <class OnTask>
  void work(int t, OnTask&& on_task);
  int take_own(int t);                    // the next task of range t, from its front, or -1
  int take_other(int t);                  // a task from the back of another range, or -1
  bool wait_for_run(std::uint64_t seen);  // false when the pool stops

  // A range of tasks [front, back), front in the low 32 bits: taken from either end at once.
  struct alignas(64) Range {
    std::atomic<std::uint64_t> front_back{0};
  };

  int threads_;
  bool spin_;  // no more threads than cores: waiting by spinning takes no core from the work
  std::mutex mutex_;
  std::condition_variable wake_, finished_;
  const std::function<void(int)>* task_ = nullptr;
  std::vector<Range> ranges_;  // one per thread
  std::atomic<int> done_{0};
  std::atomic<std::uint64_t> generation_{0};  // changed under mutex_, read by spinning workers
  std::atomic<int> workers_through_{0};       // workers that have finished the current generation
  std::atomic<bool> stop_{false};
  std::atomic<bool> abandoned_{false};  // the current run starts no more tasks
  std::vector<std::thread> workers_;
};

}  // namespace phong::raster
