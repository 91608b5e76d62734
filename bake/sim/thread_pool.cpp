// Workers wait for a job by spinning briefly on the generation counter (a step's phases follow
// each other within microseconds, so a sleeping worker would cost a futex wake per phase), then
// yield the core for a while (so that more threads than cores, or a busy machine, still make
// progress), then block on it with std::atomic::wait. The caller waits on the pending count the
// same way.
#include "atlas/np_assert.hpp"
#include "bake/sim/thread_pool.hpp"

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define NP_CPU_RELAX() _mm_pause()
#else
#define NP_CPU_RELAX() ((void)0)
#endif

namespace np::sim {
namespace {
constexpr int kSpinIterations = 1 << 10;           // pause instructions: a few microseconds
constexpr int kYieldIterations = kSpinIterations + (1 << 12);  // then yields, then block

// One round of waiting: true once the caller should block instead.
inline bool relax(int spin) {
  if (spin < kSpinIterations) {
    NP_CPU_RELAX();
    return false;
  }
  if (spin < kYieldIterations) {
    std::this_thread::yield();
    return false;
  }
  return true;
}
}  // namespace

ThreadPool::ThreadPool(int threads) : threads_(threads < 1 ? 1 : threads) {
  workers_.reserve(static_cast<std::size_t>(threads_ - 1));
  for (int w = 1; w < threads_; ++w) workers_.emplace_back([this, w] { worker_main(w); });
}

ThreadPool::~ThreadPool() {
  stop_.store(true, std::memory_order_relaxed);
  generation_.fetch_add(1, std::memory_order_release);
  generation_.notify_all();
  for (auto& t : workers_) t.join();
}

void ThreadPool::dispatch(Job job, void* ctx, std::int64_t n) {
  // One job at a time: a job that runs the pool again would overwrite the one in flight.
  NP_ASSERT(n >= threads_ && pending_.load(std::memory_order_relaxed) == 0);
  job_ = job;
  ctx_ = ctx;
  n_ = n;
  pending_.store(threads_ - 1, std::memory_order_relaxed);
  generation_.fetch_add(1, std::memory_order_release);  // publishes job_, ctx_, n_
  generation_.notify_all();
  job(ctx, 0, 0, range_begin(n, 1));
  for (int spin = 0; pending_.load(std::memory_order_acquire) != 0; ++spin) {
    if (relax(spin)) {
      const int left = pending_.load(std::memory_order_acquire);
      if (left != 0) pending_.wait(left, std::memory_order_acquire);
    }
  }
}

void ThreadPool::worker_main(int worker) {
  std::uint64_t seen = 0;
  for (;;) {
    std::uint64_t g = generation_.load(std::memory_order_acquire);
    for (int spin = 0; g == seen; ++spin) {
      if (relax(spin)) generation_.wait(seen, std::memory_order_acquire);
      g = generation_.load(std::memory_order_acquire);
    }
    seen = g;
    if (stop_.load(std::memory_order_relaxed)) return;
    job_(ctx_, worker, range_begin(n_, worker), range_begin(n_, worker + 1));
    if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) pending_.notify_one();
  }
}

}  // namespace np::sim
