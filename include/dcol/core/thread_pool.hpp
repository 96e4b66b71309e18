// A fork-join pool for evaluating independent pieces of work (a transcription's points) in a
// fixed set of threads that live as long as the pool: the calling thread works too, so a pool
// of size n starts n - 1 workers. One run at a time; runs do not allocate.
#pragma once

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace dcol {

class ThreadPool {
 public:
  // `threads` >= 1 is the number of threads that work in a run, the caller's included; 0 means
  // one per hardware thread.
  explicit ThreadPool(int threads) {
    threads = resolve(threads);
    workers_.reserve(static_cast<std::size_t>(threads - 1));
    for (int t = 1; t < threads; ++t) workers_.emplace_back([this, t] { work(t); });
  }
  ~ThreadPool() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stopping_ = true;
    }
    start_.notify_all();
    for (std::thread& w : workers_) w.join();
  }
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const { return static_cast<int>(workers_.size()) + 1; }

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
    Job job{count, [](void* fn, int i, int thread) { (*static_cast<Task*>(fn))(i, thread); },
            &task};
    {
      std::lock_guard<std::mutex> lock(mutex_);
      job_ = &job;
      next_.store(0, std::memory_order_relaxed);
      busy_ = static_cast<int>(workers_.size());
      ++generation_;
    }
    start_.notify_all();
    drain(job, 0);
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [this] { return busy_ == 0; });
    job_ = nullptr;
    if (error_) {
      std::exception_ptr e = error_;
      error_ = nullptr;
      std::rethrow_exception(e);
    }
  }

 private:
  struct Job {
    int count;
    void (*call)(void*, int, int);
    void* fn;
  };

  void drain(const Job& job, int thread) {
    for (int i = next_.fetch_add(1, std::memory_order_relaxed); i < job.count;
         i = next_.fetch_add(1, std::memory_order_relaxed)) {
      try {
        job.call(job.fn, i, thread);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex_);
        if (!error_) error_ = std::current_exception();
        next_.store(job.count, std::memory_order_relaxed);
      }
    }
  }

  void work(int thread) {
    unsigned long seen = 0;
    for (;;) {
      const Job* job = nullptr;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        start_.wait(lock, [&] { return stopping_ || generation_ != seen; });
        if (stopping_) return;
        seen = generation_;
        job = job_;
      }
      drain(*job, thread);
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (--busy_ == 0) done_.notify_one();
      }
    }
  }

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_, done_;
  const Job* job_ = nullptr;
  std::atomic<int> next_{0};
  int busy_ = 0;
  unsigned long generation_ = 0;
  bool stopping_ = false;
  std::exception_ptr error_;
};

}  // namespace dcol
