#include "parallel.hpp"

#include "test_scene.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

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

TEST(WorkerPool, StopsStartingTasksWhenItsWaitSaysSoAndRunsAgainAfter) {
  // Tasks of 2 ms; the caller's wait says stop at its first report (about 20 ms in): the run
  // returns false well before the 500 tasks' second, having run each task at most once, and the
  // next run on the same pool runs them all.
  for (int threads : {1, 2, 3}) {
    raster::WorkerPool pool(threads);
    constexpr int kCount = 500;
    std::vector<std::atomic<int>> runs(kCount);
    auto task = [&](int i) {
      runs[std::size_t(i)].fetch_add(1, std::memory_order_relaxed);
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    };
    const bool finished = pool.run(kCount, task, [](int) { return false; });
    EXPECT_FALSE(finished) << threads << " threads";
    int ran = 0;
    for (const auto& r : runs) {
      EXPECT_LE(r.load(), 1);
      ran += r.load();
    }
    EXPECT_LT(ran, kCount / 2) << threads << " threads";
    for (auto& r : runs) r = 0;
    EXPECT_TRUE(pool.run(kCount / 10, task, [](int) { return true; }));
    for (int i = 0; i < kCount / 10; ++i) EXPECT_EQ(runs[std::size_t(i)].load(), 1);
  }
}

}  // namespace
}  // namespace phong
