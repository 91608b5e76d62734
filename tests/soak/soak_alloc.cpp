// Counts every operator new of the process, so the soak can tell a step that allocates; linked
// in with heap_allocations(), which run_soak calls.
#include <atomic>
#include <cstdlib>
#include <new>

#include "tests/soak/soak_run.hpp"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}

void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace np::soak {

long heap_allocations() { return g_allocations.load(std::memory_order_relaxed); }

}  // namespace np::soak
