// Rows of an array shared among worker threads in contiguous chunks, with Ctrl-C. Each row is
// computed by one call that depends on nothing but its inputs, so the result is the same for
// every thread count. The caller releases the GIL around it.
#pragma once

#include <pybind11/pybind11.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <thread>
#include <vector>

namespace phong::python {

// Below this many rows a second thread costs more than it saves (and the call is over in well
// under the 100 ms Ctrl-C allows, so it runs on the calling thread without polling).
inline constexpr std::size_t kRowsPerThread = 16384;

// How often a long call looks for Ctrl-C: the workers stop between blocks of rows, so
// KeyboardInterrupt is raised within about this long plus one block.
inline constexpr std::chrono::milliseconds kSignalPoll{20};

// Calls run_chunk(begin, end, stop) over [0, rows); run_chunk returns early once stop is set.
// max_threads 0: one per hardware thread. A call of more than one chunk runs on workers while
// the calling thread takes the GIL every kSignalPoll to run Python's signal handlers; returns
// false when one raised (Ctrl-C's KeyboardInterrupt), the Python error set: the caller throws
// py::error_already_set once it holds the GIL again.
template <class F>
bool for_row_chunks(std::size_t rows, std::size_t max_threads, F&& run_chunk) {
  std::atomic<bool> stop{false};
  std::size_t limit = max_threads ? max_threads : std::max(1u, std::thread::hardware_concurrency());
  std::size_t threads = std::clamp<std::size_t>(rows / kRowsPerThread, 1, limit);
  if (rows < 2 * kRowsPerThread) {
    run_chunk(std::size_t(0), rows, stop);
    return true;
  }
  std::mutex mutex;
  std::condition_variable finished;
  std::size_t running = threads;
  bool interrupted = false;
  {
    std::vector<std::jthread> workers;
    std::size_t per = (rows + threads - 1) / threads;
    for (std::size_t t = 0; t < threads; ++t) {
      std::size_t begin = std::min(rows, t * per), end = std::min(rows, begin + per);
      workers.emplace_back([&, begin, end] {
        run_chunk(begin, end, stop);
        std::lock_guard lock(mutex);
        if (--running == 0) finished.notify_one();
      });
    }
    std::unique_lock lock(mutex);
    while (!finished.wait_for(lock, kSignalPoll, [&] { return running == 0; })) {
      if (interrupted) continue;
      lock.unlock();
      {
        pybind11::gil_scoped_acquire gil;
        interrupted = PyErr_CheckSignals() != 0;
      }
      if (interrupted) stop = true;
      lock.lock();
    }
  }
  return !interrupted;
}

}  // namespace phong::python
