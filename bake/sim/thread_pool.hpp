#pragma once
/// \file thread_pool.hpp
/// A small fixed pool of worker threads for the step's data-parallel phases. `run` splits work
/// into fixed contiguous index ranges, one per worker, in worker order, so each phase's
/// per-worker outputs can be merged in worker order; `run_chunks` hands out fixed chunks to
/// whichever worker is free, and its callers merge by chunk index. Either way every thread
/// count gives the same result. Worker 0 is the calling thread. Idle workers spin for a moment
/// before they block, so that a step's many short phases do not each pay for waking a thread.

#include <atomic>
#include <cstdint>
#include <thread>
#include <vector>

namespace np::sim {

class ThreadPool {
 public:
  /// `threads` >= 1 workers in all (threads - 1 are started here).
  explicit ThreadPool(int threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const { return threads_; }

  /// Calls `fn(worker, begin, end)` for the `size()` contiguous ranges splitting [0, n) and
  /// returns when all are done. Ranges below `min_per_worker` items run on the caller alone
  /// (as worker 0 with the whole range): correct because every caller's per-index work is
  /// independent of the partition. Never allocates.
  template <class F>
  void run(std::int64_t n, F&& fn, std::int64_t min_per_worker = 256) {
    if (n <= 0) return;
    if (workers_for(n, min_per_worker) == 1) {
      fn(0, std::int64_t{0}, n);
      return;
    }
    auto trampoline = [](void* ctx, int worker, std::int64_t b, std::int64_t e) {
      (*static_cast<F*>(ctx))(worker, b, e);
    };
    dispatch(trampoline, &fn, n);
  }

  /// Calls `fn(worker, chunk, begin, end)` for every chunk [chunk * size, min(n, (chunk + 1) *
  /// size)) of [0, n), each taken by whichever worker is free next: balanced when items differ
  /// in cost or the cores in speed. Below `min_per_worker` items per worker everything runs on
  /// the caller. The caller must keep each chunk's output by its chunk index (and merge in chunk
  /// order), never depending on which worker ran it. Never allocates.
  template <class F>
  void run_chunks(std::int64_t n, std::int64_t size, F&& fn, std::int64_t min_per_worker = 256) {
    if (n <= 0) return;
    const std::int64_t chunks = (n + size - 1) / size;
    auto one = [&](int worker, std::int64_t c) { fn(worker, c, c * size, c + 1 == chunks ? n : (c + 1) * size); };
    if (workers_for(n, min_per_worker) == 1 || chunks < threads_) {
      for (std::int64_t c = 0; c < chunks; ++c) one(0, c);
      return;
    }
    std::atomic<std::int64_t> next{0};
    run(threads_, [&](int worker, std::int64_t, std::int64_t) {
      for (std::int64_t c = next.fetch_add(1, std::memory_order_relaxed); c < chunks;
           c = next.fetch_add(1, std::memory_order_relaxed))
        one(worker, c);
    }, 1);
  }

  /// How many workers `run(n, fn, min_per_worker)` calls (1 when it runs on the caller alone).
  int workers_for(std::int64_t n, std::int64_t min_per_worker = 256) const {
    if (n <= 0) return 0;
    if (threads_ == 1 || (!force_parallel_ && n < min_per_worker * threads_) || n < threads_) return 1;
    return threads_;
  }

  /// Tests: split even small ranges across workers, to exercise the parallel paths.
  void set_force_parallel(bool on) { force_parallel_ = on; }

  /// Start of worker w's range when [0, n) is split into `size()` parts.
  std::int64_t range_begin(std::int64_t n, int w) const { return n * w / threads_; }

 private:
  using Job = void (*)(void*, int, std::int64_t, std::int64_t);
  void dispatch(Job job, void* ctx, std::int64_t n);
  void worker_main(int worker);

  int threads_ = 1;
  std::vector<std::thread> workers_;
  // Written by the caller before generation_ is bumped (release), read by workers after they
  // see the new generation (acquire).
  Job job_ = nullptr;
  void* ctx_ = nullptr;
  std::int64_t n_ = 0;
  std::atomic<std::uint64_t> generation_{0};
  std::atomic<int> pending_{0};
  std::atomic<bool> stop_{false};
  bool force_parallel_ = false;
};

}  // namespace np::sim
