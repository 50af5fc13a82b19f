#include "parallel.hpp"

#include "test_scene.hpp"

#include <gtest/gtest.h>

#include <atomic>

namespace phong {
namespace {

using namespace testing;

TEST(WorkerPool, RunsEveryTaskExactlyOnceWhateverTheThreadCount) {
  // Each thread takes its own range of tasks from the front and the others' from the back: no
  // task may be run twice or skipped, however the ranges divide (fewer tasks than threads,
  // uneven splits), run after run on the same pool.
  for (int threads : {1, 2, 3, 8}) {
    raster::WorkerPool pool(threads);
    for (int count : {0, 1, 2, 5, 17, 1000}) {
      std::vector<std::atomic<int>> runs(std::size_t(count) + 1);
      for (int round = 0; round < 3; ++round)
        pool.run(count,
                 [&](int i) { runs[std::size_t(i)].fetch_add(1, std::memory_order_relaxed); });
      for (int i = 0; i < count; ++i)
        ASSERT_EQ(runs[std::size_t(i)].load(), 3)
            << threads << " threads, " << count << " tasks, task " << i;
      EXPECT_EQ(runs[std::size_t(count)].load(), 0) << threads << " threads, " << count << " tasks";
    }
  }
}

}  // namespace
}  // namespace phong
