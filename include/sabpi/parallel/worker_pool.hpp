// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// `WorkerPool`: a fixed set of threads that run one loop body over an index range at a time,
/// the calling thread taking part. What the parallel Explore steps of the belief-tree planners
/// run on (docs/parallel.md). Standard library only.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <mutex>
#include <thread>
#include <type_traits>
#include <vector>

namespace sabpi {

/// \brief `threads - 1` worker threads plus the caller of `for_each`.
///
/// `for_each(n, body)` calls `body(i)` once for every i in [0, n), in chunks handed out in
/// turn to whichever thread is free, and returns when all are done. Which thread runs which i
/// is not fixed, so `body` must write only to what index i owns; a caller that needs a result
/// independent of the thread count (the planners do) makes each `body(i)` depend on i alone.
/// An exception thrown by a body is rethrown by `for_each`: the one of the smallest index
/// among those that threw, so that it too does not depend on the scheduling.
///
/// Between calls the workers spin for a few microseconds (a planner calls `for_each` every
/// few hundred microseconds) and then sleep on an atomic wait; the destructor stops them.
class WorkerPool {
 public:
  /// `threads` >= 1 threads in all (1: no worker, `for_each` runs on the caller alone).
  explicit WorkerPool(unsigned threads) {
    const unsigned workers = std::max(threads, 1U) - 1;
    workers_.reserve(workers);
    for (unsigned w = 0; w < workers; ++w) workers_.emplace_back([this] { work(); });
  }

  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  ~WorkerPool() {
    stopping_.store(true, std::memory_order_relaxed);
    generation_.fetch_add(1, std::memory_order_release);
    generation_.notify_all();
    workers_.clear();  // joins
  }

  /// Threads in all, the caller's included.
  [[nodiscard]] unsigned size() const { return static_cast<unsigned>(workers_.size()) + 1; }

  /// Runs `body(i)` for every i in [0, n) on all threads; returns when every call has returned.
  /// Not reentrant: one `for_each` at a time per pool.
  template <class Body>
  void for_each(std::size_t n, Body&& body) {
    if (n == 0) return;
    failure_ = {};
    if (workers_.empty()) {
      run_range(n, &body);
    } else {
      using Plain = std::remove_reference_t<Body>;
      job_ = {const_cast<void*>(static_cast<const void*>(&body)),
              [](void* b, std::size_t i) { (*static_cast<Plain*>(b))(i); }};
      n_ = n;
      next_.store(0, std::memory_order_relaxed);
      busy_.store(static_cast<unsigned>(workers_.size()), std::memory_order_relaxed);
      generation_.fetch_add(1, std::memory_order_release);
      generation_.notify_all();
      run_chunks();
      // Wait for the workers to leave this job (spin first: they are usually just done).
      for (int spin = 0; busy_.load(std::memory_order_acquire) != 0; ++spin) {
        if (spin < spin_limit) continue;
        const unsigned busy = busy_.load(std::memory_order_acquire);
        if (busy != 0) busy_.wait(busy, std::memory_order_acquire);
      }
    }
    if (failure_.error) std::rethrow_exception(failure_.error);
  }

 private:
  struct Job {
    void* body = nullptr;
    void (*call)(void*, std::size_t) = nullptr;
  };
  struct Failure {
    std::size_t index = SIZE_MAX;
    std::exception_ptr error;
  };

  /// Indices per hand-out: small enough to balance uneven bodies, large enough that the
  /// shared counter is not contended.
  static constexpr std::size_t chunk = 4;
  /// Spins before sleeping (each a relaxed load: about 10 µs in all).
  static constexpr int spin_limit = 4000;

  template <class Body>
  void run_range(std::size_t n, Body* body) {
    for (std::size_t i = 0; i < n; ++i) call(i, [&] { (*body)(i); });
  }

  void run_chunks() {
    for (;;) {
      const std::size_t begin = next_.fetch_add(chunk, std::memory_order_relaxed);
      if (begin >= n_) return;
      const std::size_t end = std::min(begin + chunk, n_);
      for (std::size_t i = begin; i < end; ++i) call(i, [&] { job_.call(job_.body, i); });
    }
  }

  /// Runs f, recording its exception if it throws (the smallest index wins).
  template <class F>
  void call(std::size_t i, F&& f) {
    try {
      f();
    } catch (...) {
      const std::lock_guard lock(failure_mutex_);
      if (i < failure_.index) failure_ = {i, std::current_exception()};
    }
  }

  void work() {
    // Not a load: the first job may be posted before this thread first runs.
    std::uint64_t seen = 0;
    for (;;) {
      for (int spin = 0; generation_.load(std::memory_order_acquire) == seen; ++spin)
        if (spin >= spin_limit) generation_.wait(seen, std::memory_order_acquire);
      seen = generation_.load(std::memory_order_acquire);
      if (stopping_.load(std::memory_order_relaxed)) return;
      run_chunks();
      if (busy_.fetch_sub(1, std::memory_order_acq_rel) == 1) busy_.notify_one();
    }
  }

  Job job_;
  std::size_t n_ = 0;
  std::atomic<std::size_t> next_{0};
  std::atomic<unsigned> busy_{0};             ///< workers not yet done with the current job
  std::atomic<std::uint64_t> generation_{0};  ///< bumped once per job (and to stop)
  std::atomic<bool> stopping_{false};
  std::mutex failure_mutex_;
  Failure failure_;
  std::vector<std::jthread> workers_;  ///< last: joined before the rest is destroyed
};

}  // namespace sabpi
