#include "allocation_counter.h"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cstdlib>
#include <vector>

namespace ajar::test_support {
namespace {

// The witness is not blind: a std::vector (operator new) and a std::malloc (Eigen's way to the
// heap) made while counting are counted. (Not an Eigen::VectorXd: with eigen_assert live, the
// counter's set_is_malloc_allowed(false) would abort on it, as it should.)
TEST(AllocationCounterTest, SeesHeapAllocations) {
  if (!CountsAllocations()) GTEST_SKIP() << "the allocator cannot be interposed here";
  volatile int size = 16;
  double sum = 0;
  AllocationCounter counter;
  {
    std::vector<double> heap_std(static_cast<std::size_t>(size), 2.0);
    double* volatile raw = static_cast<double*>(std::malloc(sizeof(double) * 4));
    raw[0] = 1.0;
    sum = heap_std.back() + raw[0];
    std::free(raw);
  }
  EXPECT_GE(counter.Stop(), 2);
  EXPECT_EQ(sum, 3.0);
}

TEST(AllocationCounterTest, CountsNothingWithoutAllocation) {
  AllocationCounter counter;
  Eigen::Matrix<double, 7, 7> M = Eigen::Matrix<double, 7, 7>::Identity();
  M(1, 2) = 3;
  EXPECT_EQ(counter.Stop(), 0);
  EXPECT_EQ(M.sum(), 10.0);
}

}  // namespace
}  // namespace ajar::test_support
