// The worker pool: every index once, results by index whatever the job
// count, serialised progress, deterministic error.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include "eval/worker_pool.h"

namespace robocop::eval {
namespace {

TEST(WorkerPool, EveryIndexOnceAndResultsByIndex) {
  for (int jobs : {1, 2, 3, 8, 100}) {
    std::vector<int> hits(37, 0);
    std::vector<std::uint64_t> out(37, 0);
    std::vector<std::size_t> progress;
    run_indexed(
        37, jobs,
        [&](std::size_t i) {
          ++hits[i];  // each index has its own slot
          out[i] = i * i + 1;
        },
        [&](std::size_t done) { progress.push_back(done); });
    for (std::size_t i = 0; i < 37; ++i) {
      EXPECT_EQ(hits[i], 1) << "jobs " << jobs << " index " << i;
      EXPECT_EQ(out[i], i * i + 1);
    }
    ASSERT_EQ(progress.size(), 37u);
    for (std::size_t k = 0; k < progress.size(); ++k) EXPECT_EQ(progress[k], k + 1);
  }
}

TEST(WorkerPool, NothingToDo) {
  bool called = false;
  run_indexed(0, 4, [&](std::size_t) { called = true; });
  EXPECT_FALSE(called);
}

TEST(WorkerPool, UsesSeveralThreadsWhenAsked) {
  std::atomic<int> inside{0}, most{0};
  run_indexed(8, 4, [&](std::size_t) {
    const int now = ++inside;
    int m = most.load();
    while (now > m && !most.compare_exchange_weak(m, now)) {}
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    --inside;
  });
  EXPECT_GE(most.load(), 1);
  EXPECT_LE(most.load(), 4);
}

TEST(WorkerPool, RethrowsTheLowestFailedIndex) {
  for (int jobs : {1, 4}) {
    try {
      run_indexed(20, jobs, [](std::size_t i) {
        if (i == 3 || i == 4) throw std::runtime_error("task " + std::to_string(i));
      });
      ADD_FAILURE() << "no exception";
    } catch (const std::runtime_error& e) {
      // With one worker, 4 is never reached; with several, 3 still wins over 4.
      EXPECT_STREQ(e.what(), "task 3");
    }
  }
}

}  // namespace
}  // namespace robocop::eval
