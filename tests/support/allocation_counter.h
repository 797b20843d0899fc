#pragma once
// Counts heap allocations in a stretch of test code: the witness of the "no allocation in a
// control cycle" contract.
//
// Eigen's own check (EIGEN_RUNTIME_NO_MALLOC with set_is_malloc_allowed(false)) is an eigen_assert,
// which NDEBUG (the Release default) compiles out. So on glibc this library also interposes the C
// allocator (malloc, calloc, realloc) with counting versions that forward to glibc. Eigen allocates
// through std::malloc and libstdc++'s operator new ends in malloc, so both are seen. Linking this
// library into a test executable changes nothing else: the hooks only count.
namespace ajar::test_support {

/// False where the allocator cannot be interposed (not glibc, or a sanitizer build, whose runtime
/// owns malloc): counts are then always 0, and the allocation checks prove nothing there (the
/// normal build runs them).
bool CountsAllocations();

/// Counts from construction until Stop() and forbids Eigen's heap meanwhile (in builds where
/// eigen_assert is live).
class AllocationCounter {
 public:
  AllocationCounter();
  ~AllocationCounter();
  AllocationCounter(const AllocationCounter&) = delete;
  AllocationCounter& operator=(const AllocationCounter&) = delete;
  /// Stops counting and returns the number of allocations seen.
  long Stop();
};

}  // namespace ajar::test_support
