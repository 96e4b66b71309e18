// The fork-join pool: every task runs once, on a thread index in range, and a task's exception
// reaches the caller.
#include "dcol/core/thread_pool.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

namespace {

TEST(ThreadPool, RunsEveryTaskOnceOnAThreadInRange) {
  dcol::ThreadPool pool(3);
  ASSERT_EQ(pool.size(), 3);
  for (int count : {0, 1, 2, 7, 1000}) {
    std::vector<std::atomic<int>> runs(static_cast<std::size_t>(count));
    std::atomic<bool> thread_in_range{true};
    for (int repeat = 0; repeat < 20; ++repeat) {
      pool.run(count, [&](int i, int thread) {
        runs[static_cast<std::size_t>(i)].fetch_add(1);
        if (thread < 0 || thread >= pool.size()) thread_in_range = false;
      });
    }
    for (int i = 0; i < count; ++i) EXPECT_EQ(runs[static_cast<std::size_t>(i)].load(), 20);
    EXPECT_TRUE(thread_in_range);
  }
}

TEST(ThreadPool, PerThreadSlotsAreNeverShared) {
  // Each thread index is used by one thread at a time: unsynchronised per-thread sums add up.
  dcol::ThreadPool pool(4);
  std::vector<long> sums(static_cast<std::size_t>(pool.size()), 0);
  pool.run(100000, [&](int i, int thread) { sums[static_cast<std::size_t>(thread)] += i; });
  long total = 0;
  for (long s : sums) total += s;
  EXPECT_EQ(total, 100000L * 99999L / 2);
}

TEST(ThreadPool, RethrowsTheFirstExceptionAndStaysUsable) {
  dcol::ThreadPool pool(2);
  EXPECT_THROW(pool.run(50,
                        [](int i, int) {
                          if (i == 13) throw std::runtime_error("task 13");
                        }),
               std::runtime_error);
  std::atomic<int> count{0};
  pool.run(10, [&](int, int) { ++count; });
  EXPECT_EQ(count.load(), 10);
}

TEST(ThreadPool, ZeroMeansOneThreadPerCore) {
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  EXPECT_EQ(dcol::ThreadPool(0).size(), cores);
  EXPECT_EQ(dcol::ThreadPool::resolve(0), cores);
  EXPECT_EQ(dcol::ThreadPool::resolve(-2), cores);
  EXPECT_EQ(dcol::ThreadPool::resolve(5), 5);
  EXPECT_EQ(dcol::ThreadPool(5).size(), 5);
}

// A worker joins a run whether it is still awake from the run before or has gone to sleep and
// must be woken: the run's first task holds the caller until another thread has run a task
// (a lost wake-up would hold it until the time-out).
TEST(ThreadPool, WorkersJoinRunsAwakeAndAfterSleeping) {
  dcol::ThreadPool pool(2);
  for (const auto pause : {std::chrono::microseconds(0), 3 * dcol::ThreadPool::kStayAwake,
                           std::chrono::microseconds(0)}) {
    std::this_thread::sleep_for(pause);
    std::atomic<bool> worker_ran{false};
    pool.run(2, [&](int, int thread) {
      if (thread != 0) {
        worker_ran = true;
        return;
      }
      const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
      while (!worker_ran && std::chrono::steady_clock::now() < until) std::this_thread::yield();
    });
    EXPECT_TRUE(worker_ran) << "after a pause of " << pause.count() << " us";
  }
}

// Runs of every size with pauses shorter and longer than the workers stay awake: every task
// runs once per run, none after its run returned (a worker joining a finished run would).
TEST(ThreadPool, RunsWithAndWithoutPausesRunEveryTaskOnce) {
  dcol::ThreadPool pool(3);
  std::atomic<int> running_after_return{0};
  for (int r = 0; r < 120; ++r) {
    if (r % 4 == 3) std::this_thread::sleep_for(2 * dcol::ThreadPool::kStayAwake);
    const int count = 1 + r % 7;
    std::vector<std::atomic<int>> runs(static_cast<std::size_t>(count));
    std::atomic<bool> returned{false};
    pool.run(count, [&](int i, int) {
      if (returned) ++running_after_return;
      runs[static_cast<std::size_t>(i)].fetch_add(1);
    });
    returned = true;
    for (int i = 0; i < count; ++i) ASSERT_EQ(runs[static_cast<std::size_t>(i)].load(), 1) << r;
  }
  EXPECT_EQ(running_after_return.load(), 0);
}

}  // namespace
