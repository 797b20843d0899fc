#pragma once
// Small helpers shared by the controller tests.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <initializer_list>
#include <sstream>

#include "ajar/controller/types.h"

namespace ajar::controller::test {

/// A VectorJ from a literal list: Vec({1, 2, 3}).
inline VectorJ Vec(std::initializer_list<double> values) {
  VectorJ v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (const double value : values) v(i++) = value;
  return v;
}

/// Every entry of `actual` within `tolerance` of `expected`, and the sizes equal.
template <typename A, typename B>
::testing::AssertionResult NearEach(const Eigen::MatrixBase<A>& actual,
                                    const Eigen::MatrixBase<B>& expected, double tolerance) {
  if (actual.rows() != expected.rows() || actual.cols() != expected.cols()) {
    return ::testing::AssertionFailure()
           << "size " << actual.rows() << "x" << actual.cols() << ", expected " << expected.rows()
           << "x" << expected.cols();
  }
  for (Eigen::Index r = 0; r < actual.rows(); ++r) {
    for (Eigen::Index c = 0; c < actual.cols(); ++c) {
      const double error = std::abs(actual(r, c) - expected(r, c));
      if (!(error <= tolerance)) {
        std::ostringstream out;
        out.precision(17);
        out << "entry (" << r << "," << c << ") is " << actual(r, c) << ", expected "
            << expected(r, c) << " (error " << error << " > " << tolerance << ")\nactual:\n"
            << actual << "\nexpected:\n"
            << expected;
        return ::testing::AssertionFailure() << out.str();
      }
    }
  }
  return ::testing::AssertionSuccess();
}

}  // namespace ajar::controller::test
