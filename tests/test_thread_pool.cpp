// The fork-join pool: every task runs once, on a thread index in range, and a task's exception
// reaches the caller.
#include "dcol/core/thread_pool.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <memory>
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

// A worker joins a run whether it is still awake from the run before or asleep and woken: the
// run's first task holds the caller until another thread has run a task (a lost wake-up would
// hold it until the time-out).
TEST(ThreadPool, WorkersJoinRunsAwakeAndAfterSleeping) {
  dcol::ThreadPool pool(2);
  const auto within = [](auto condition) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (!condition() && std::chrono::steady_clock::now() < until) std::this_thread::yield();
    return condition();
  };
  for (const bool asleep : {false, true, false}) {
    if (asleep) {
      ASSERT_TRUE(within([&] { return pool.sleeping() == 1; }));
    }
    std::atomic<bool> worker_ran{false};
    pool.run(2, [&](int, int thread) {
      if (thread != 0) {
        worker_ran = true;
        return;
      }
      within([&] { return worker_ran.load(); });
    });
    EXPECT_TRUE(worker_ran) << (asleep ? "woken" : "awake");
  }
}

// Runs of every size with pauses shorter and longer than the workers stay awake: every task
// runs once per run and all have returned when the run does. Each run's state lives on the heap
// and is freed (and poisoned) right after it, so a worker that touched a finished run would
// count in the wrong place or, under AddressSanitizer, fault.
TEST(ThreadPool, RunsWithAndWithoutPausesRunEveryTaskOnce) {
  dcol::ThreadPool pool(3);
  for (int r = 0; r < 120; ++r) {
    if (r % 4 == 3) std::this_thread::sleep_for(2 * dcol::ThreadPool::kStayAwake);
    const int count = 2 + r % 7;
    auto runs = std::make_unique<std::vector<std::atomic<int>>>(static_cast<std::size_t>(count));
    auto finished = std::make_unique<std::atomic<int>>(0);
    pool.run(count, [&runs, &finished](int i, int) {
      if (i % 3 == 0) std::this_thread::sleep_for(std::chrono::microseconds(50));
      (*runs)[static_cast<std::size_t>(i)].fetch_add(1);
      finished->fetch_add(1);
    });
    ASSERT_EQ(finished->load(), count) << r;
    for (int i = 0; i < count; ++i) ASSERT_EQ((*runs)[static_cast<std::size_t>(i)].load(), 1) << r;
    for (auto& n : *runs) n = -1000;
    finished->store(-1000);
  }
}

// Each thread runs tasks of its own block (thread t of n: [count t / n, count (t + 1) / n)) in
// order first, and others' only once its own block is taken: after a task from another block a
// thread never returns to its own.
TEST(ThreadPool, EachThreadDrainsItsOwnBlockBeforeTakingOthers) {
  dcol::ThreadPool pool(3);
  const int n = pool.size();
  for (int count : {3, 10, 301, 3000}) {
    for (int repeat = 0; repeat < 20; ++repeat) {
      std::vector<std::vector<int>> ran(static_cast<std::size_t>(n));
      for (auto& r : ran) r.reserve(static_cast<std::size_t>(count));
      pool.run(count, [&](int i, int thread) {
        if (i % 7 == 0) std::this_thread::sleep_for(std::chrono::microseconds(20));
        ran[static_cast<std::size_t>(thread)].push_back(i);
      });
      int total = 0;
      for (int t = 0; t < n; ++t) {
        const long first = static_cast<long>(count) * t / n,
                   end = static_cast<long>(count) * (t + 1) / n;
        const std::vector<int>& mine = ran[static_cast<std::size_t>(t)];
        total += static_cast<int>(mine.size());
        std::size_t k = 0;
        for (; k < mine.size() && mine[k] >= first && mine[k] < end; ++k) {
          if (k > 0) {
            ASSERT_LT(mine[k - 1], mine[k]) << "thread " << t << ", count " << count;
          }
        }
        for (; k < mine.size(); ++k) {
          ASSERT_FALSE(mine[k] >= first && mine[k] < end)
              << "thread " << t << " went back to its own block, count " << count;
        }
      }
      ASSERT_EQ(total, count);
    }
  }
}

// A thread held up in a task does not hold up its block: the other thread takes the rest. Task
// 50 (the first of block 1) waits until tasks 51 to 99 are done, which only the other can do.
TEST(ThreadPool, TheOthersTakeTheBlockOfAThreadHeldUp) {
  dcol::ThreadPool pool(2);
  const int count = 100;
  std::vector<std::atomic<int>> thread_of(count);
  std::atomic<int> rest_done{0};
  std::atomic<bool> waited_out{false};
  pool.run(count, [&](int i, int thread) {
    if (i == count / 2) {
      const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
      while (rest_done.load() < count / 2 - 1) {
        if (std::chrono::steady_clock::now() > until) {
          waited_out = true;
          break;
        }
        std::this_thread::sleep_for(std::chrono::microseconds(100));
      }
    } else if (i > count / 2) {
      rest_done.fetch_add(1);
    }
    thread_of[static_cast<std::size_t>(i)] = thread;
  });
  EXPECT_FALSE(waited_out);
  const int sleeper = thread_of[count / 2];
  int taken_by_the_other = 0;
  for (int i = count / 2 + 1; i < count; ++i) taken_by_the_other += thread_of[i] != sleeper;
  EXPECT_EQ(taken_by_the_other, count / 2 - 1);
}

// Tasks passed as named (lvalue) callables, also const ones.
TEST(ThreadPool, AcceptsNamedCallables) {
  dcol::ThreadPool pool(2);
  std::atomic<int> sum{0};
  auto add = [&sum](int i, int) { sum += i; };
  pool.run(10, add);
  const auto add_const = add;
  pool.run(10, add_const);
  EXPECT_EQ(sum.load(), 90);
}

}  // namespace
