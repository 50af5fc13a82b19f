#include "workers.hpp"

#include <algorithm>
#include <system_error>
#include <thread>
#include <vector>

namespace phong {

int encoder_threads(int requested) {
  if (requested > 0) return requested;
  return int(std::max(1u, std::thread::hardware_concurrency()));
}

void run_on_workers(int count, const std::function<void()>& work) {
  std::vector<std::jthread> helpers;
  try {
    for (int t = 1; t < count; ++t) helpers.emplace_back(work);
  } catch (const std::system_error&) {
    // No more threads to be had: the ones started and this one share the jobs.
  }
  work();
}

}  // namespace phong
