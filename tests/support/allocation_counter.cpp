#include "allocation_counter.h"

#include <Eigen/Core>
#include <atomic>
#include <cstddef>

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
void CountAllocation() {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace

#if defined(__GLIBC__) && !defined(AJAR_SANITIZE)
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void* malloc(std::size_t size) noexcept {
  CountAllocation();
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) noexcept {
  CountAllocation();
  return __libc_calloc(count, size);
}
void* realloc(void* p, std::size_t size) noexcept {
  CountAllocation();
  return __libc_realloc(p, size);
}
}
#endif

namespace ajar::test_support {

bool CountsAllocations() {
#if defined(__GLIBC__) && !defined(AJAR_SANITIZE)
  return true;
#else
  return false;
#endif
}

AllocationCounter::AllocationCounter() {
  g_allocations = 0;
  Eigen::internal::set_is_malloc_allowed(false);
  g_counting = true;
}

AllocationCounter::~AllocationCounter() {
  g_counting = false;
  Eigen::internal::set_is_malloc_allowed(true);
}

long AllocationCounter::Stop() {
  g_counting = false;
  Eigen::internal::set_is_malloc_allowed(true);
  return g_allocations.load();
}

}  // namespace ajar::test_support
