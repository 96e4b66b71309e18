// A fork-join pool for evaluating independent pieces of work (a transcription's points) in a
// fixed set of threads that live as long as the pool: the calling thread works too, so a pool
// of size n starts n - 1 workers. One run at a time; runs do not allocate.
//
// Waking a sleeping thread is slow where cores are virtual: on a 2-core VM a notification costs
// the caller 40 to 180 us and the worker starts 100 to 500 us later, more than a run of a small
// grid's derivatives takes. So after a run the workers stay awake for a while (kStayAwake),
// polling for the next run with the processor's pause hint between polls (sched_yield instead
// slowed a memory-bound loop on the other core 1.7 times there, pausing by about 15 %), and the
// caller only notifies workers that went to sleep; and the caller never waits for a worker that has
// not joined the run: once every task is taken it waits only for the tasks still running.
//
// Each thread has a block of a run's tasks, the same block in every run of the same size, and
// takes tasks from the others' blocks only when its own is done: what a task leaves in memory for
// the next run (a point's Jacobian kept for its Hessian) then stays in the cache of its core.
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>
#include <type_traits>
#include <vector>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace dcol {

class ThreadPool {
 public:
  // How long a worker polls for the next run before it sleeps: longer than the gaps between the
  // evaluations of one solver iteration on small grids (the linear solves in between).
  static constexpr std::chrono::microseconds kStayAwake{5000};

  // `threads` >= 1 is the number of threads that work in a run, the caller's included; 0 means
  // one per hardware thread.
  explicit ThreadPool(int threads) {
    threads = resolve(threads);
    blocks_ = std::make_unique<Block[]>(static_cast<std::size_t>(threads));
    workers_.reserve(static_cast<std::size_t>(threads - 1));
    for (int t = 1; t < threads; ++t) workers_.emplace_back([this, t] { work(t); });
  }
  ~ThreadPool() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stopping_.store(true, std::memory_order_release);
    }
    start_.notify_all();
    for (std::thread& w : workers_) w.join();
  }
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const { return static_cast<int>(workers_.size()) + 1; }

  // Workers waiting for a run in the kernel (not polling); for tests and diagnostics.
  int sleeping() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return sleeping_;
  }

  // The number of threads a request for `threads` means: itself when positive, else one per
  // hardware thread (at least 1).
  static int resolve(int threads) {
    return threads > 0 ? threads
                       : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  }

  // Calls task(i, thread) once for every i in [0, count), thread in [0, size()) naming the thread
  // that runs it (thread 0 is the caller), and returns when all calls have returned. Calls on one
  // thread are sequential. The first exception a call throws is rethrown here after the others
  // have finished; tasks not yet started are then skipped.
  template <class Task>
  void run(int count, Task&& task) {
    if (count <= 0) return;
    if (workers_.empty() || count == 1) {
      for (int i = 0; i < count; ++i) task(i, 0);
      return;
    }
    using Callable = std::remove_reference_t<Task>;
    Job job{[](void* fn, int i, int thread) { (*static_cast<Callable*>(fn))(i, thread); },
            const_cast<void*>(static_cast<const void*>(std::addressof(task)))};
    bool wake = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      job_ = &job;
      const int n = size();
      for (int t = 0; t < n; ++t) {
        blocks_[t].next.store(static_cast<int>(static_cast<long>(count) * t / n),
                              std::memory_order_relaxed);
        blocks_[t].end = static_cast<int>(static_cast<long>(count) * (t + 1) / n);
      }
      generation_.fetch_add(1, std::memory_order_release);
      wake = sleeping_ > 0;
    }
    if (wake) start_.notify_all();
    drain(job, 0);
    // Every task is taken: wait for those still running on workers that joined (polling while
    // they are short, then in the kernel), then close the run so that a worker arriving late
    // does not join it.
    poll_awake([this] { return joined_.load(std::memory_order_acquire) == 0; });
    {
      std::unique_lock<std::mutex> lock(mutex_);
      caller_waiting_ = true;
      done_.wait(lock, [this] { return joined_.load(std::memory_order_relaxed) == 0; });
      caller_waiting_ = false;
      job_ = nullptr;
    }
    if (error_) {
      std::exception_ptr e = error_;
      error_ = nullptr;
      std::rethrow_exception(e);
    }
  }

 private:
  struct Job {
    void (*call)(void*, int, int);
    void* fn;
  };

  // Tasks [next, end) of one thread's block; next is taken by every task: a cache line of its own.
  struct alignas(64) Block {
    std::atomic<int> next{0};
    int end = 0;
  };

  // The thread's own block first, then the others' in turn.
  void drain(const Job& job, int thread) {
    const int n = size();
    for (int k = 0; k < n; ++k) {
      Block& block = blocks_[(thread + k) % n];
      for (int i = block.next.fetch_add(1, std::memory_order_relaxed); i < block.end;
           i = block.next.fetch_add(1, std::memory_order_relaxed)) {
        try {
          job.call(job.fn, i, thread);
        } catch (...) {
          std::lock_guard<std::mutex> lock(mutex_);
          if (!error_) error_ = std::current_exception();
          for (int t = 0; t < n; ++t) {
            blocks_[t].next.store(blocks_[t].end, std::memory_order_relaxed);
          }
        }
      }
    }
  }

  bool tasks_left() const {
    for (int t = 0; t < size(); ++t) {
      if (blocks_[t].next.load(std::memory_order_relaxed) < blocks_[t].end) return true;
    }
    return false;
  }

  // A short wait that leaves the core's resources to others, without a system call.
  static void relax() {
    for (int i = 0; i < 16; ++i) {
#if defined(__x86_64__) || defined(__i386__)
      _mm_pause();
#elif defined(__aarch64__) || defined(__arm__)
      asm volatile("yield");
#else
      std::atomic_signal_fence(std::memory_order_seq_cst);
#endif
    }
  }

  // Polls `done` for kStayAwake, relaxing between polls; false when it did not hold by then.
  template <class Done>
  static bool poll_awake(Done done) {
    const auto until = std::chrono::steady_clock::now() + kStayAwake;
    for (int polls = 0;; ++polls) {
      if (done()) return true;
      if (polls % 64 == 63 && std::chrono::steady_clock::now() > until) return false;
      relax();
    }
  }

  void work(int thread) {
    unsigned long seen = 0;
    const auto run_or_stop = [&] {
      return generation_.load(std::memory_order_acquire) != seen ||
             stopping_.load(std::memory_order_acquire);
    };
    for (;;) {
      const bool awake = poll_awake(run_or_stop);
      const Job* job = nullptr;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        if (!awake) {
          ++sleeping_;
          start_.wait(lock, run_or_stop);
          --sleeping_;
        }
        if (stopping_.load(std::memory_order_relaxed)) return;
        seen = generation_.load(std::memory_order_relaxed);
        // Join only while tasks are left: the caller then waits for this thread's tasks.
        if (job_ == nullptr || !tasks_left()) continue;
        job = job_;
        joined_.fetch_add(1, std::memory_order_relaxed);
      }
      drain(*job, thread);
      std::lock_guard<std::mutex> lock(mutex_);
      if (joined_.fetch_sub(1, std::memory_order_release) == 1 && caller_waiting_) {
        done_.notify_one();
      }
    }
  }

  std::vector<std::thread> workers_;
  mutable std::mutex mutex_;
  std::condition_variable start_, done_;
  const Job* job_ = nullptr;
  std::unique_ptr<Block[]> blocks_;         // one per thread, the caller's first
  alignas(64) std::atomic<int> joined_{0};  // workers in the current run
  int sleeping_ = 0;                        // workers waiting on start_
  bool caller_waiting_ = false;             // the caller waits on done_
  std::atomic<unsigned long> generation_{0};
  std::atomic<bool> stopping_{false};
  std::exception_ptr error_;
};

}  // namespace dcol
