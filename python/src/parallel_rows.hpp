// Rows of an array shared among worker threads in contiguous chunks. Each row is computed by
// one call that depends on nothing but its inputs, so the result is the same for every thread
// count. The caller releases the GIL around it.
#pragma once

#include <algorithm>
#include <cstddef>
#include <thread>
#include <vector>

namespace phong::python {

// Below this many rows a second thread costs more than it saves.
inline constexpr std::size_t kRowsPerThread = 16384;

// max_threads 0: one per hardware thread.
template <class F>
void for_row_chunks(std::size_t rows, std::size_t max_threads, F&& run_chunk /* (begin, end) */) {
  std::size_t limit = max_threads ? max_threads : std::max(1u, std::thread::hardware_concurrency());
  std::size_t threads = std::clamp<std::size_t>(rows / kRowsPerThread, 1, limit);
  if (threads == 1) {
    run_chunk(std::size_t(0), rows);
    return;
  }
  std::vector<std::jthread> workers;
  std::size_t per = (rows + threads - 1) / threads;
  for (std::size_t t = 1; t < threads; ++t) {
    std::size_t begin = std::min(rows, t * per), end = std::min(rows, begin + per);
    workers.emplace_back([&run_chunk, begin, end] { run_chunk(begin, end); });
  }
  run_chunk(std::size_t(0), std::min(rows, per));
}

}  // namespace phong::python
