#include "ajar/geometry/segment_box.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <random>

namespace ajar::geometry {
namespace {

const Eigen::Vector3d kUnitHalf(1, 1, 1);  // the box [-1, 1]^3

TEST(ClosestSegmentBoxTest, ParallelToAFaceTakesTheMiddleOfTheNearestStretch) {
  // x = 2, z = 0, y from -1 to 1: every point is 1 from the face x = 1; the middle is (2, 0, 0).
  const SegmentBoxClosest c =
      ClosestSegmentBox(Eigen::Vector3d(2, -1, 0), Eigen::Vector3d(2, 1, 0), kUnitHalf);
  EXPECT_DOUBLE_EQ(c.distance_m, 1.0);
  EXPECT_TRUE(c.p_B_on_segment.isApprox(Eigen::Vector3d(2, 0, 0), 1e-15));
  EXPECT_TRUE(c.p_B_on_box.isApprox(Eigen::Vector3d(1, 0, 0), 1e-15));
  // z from -3 to 3: only z in [-1, 1] (t in [1/3, 2/3]) is 1 away; the middle is z = 0 again.
  const SegmentBoxClosest d =
      ClosestSegmentBox(Eigen::Vector3d(2, 0, -3), Eigen::Vector3d(2, 0, 3), kUnitHalf);
  EXPECT_DOUBLE_EQ(d.distance_m, 1.0);
  EXPECT_NEAR(d.p_B_on_segment.z(), 0.0, 1e-12);
}

TEST(ClosestSegmentBoxTest, NearestAnEdgeAcrossThePieces) {
  // (2 - 2t, 2t, 2): f = 1 + (1 - 2t)^2 on either side of t = 1/2, where x and y cross their
  // faces together: the point (1, 1, 2), 1 above the edge's top corner (1, 1, 1).
  const SegmentBoxClosest c =
      ClosestSegmentBox(Eigen::Vector3d(2, 0, 2), Eigen::Vector3d(0, 2, 2), kUnitHalf);
  EXPECT_NEAR(c.distance_m, 1.0, 1e-15);
  EXPECT_TRUE(c.p_B_on_segment.isApprox(Eigen::Vector3d(1, 1, 2), 1e-15));
  EXPECT_TRUE(c.p_B_on_box.isApprox(Eigen::Vector3d(1, 1, 1), 1e-15));
}

TEST(ClosestSegmentBoxTest, AnEndNearestACornerAndAPointSegment) {
  // From (3, 3, 0) away from the box: the end itself, sqrt(8) from the edge point (1, 1, 0).
  const SegmentBoxClosest c =
      ClosestSegmentBox(Eigen::Vector3d(3, 3, 0), Eigen::Vector3d(3, 5, 0), kUnitHalf);
  EXPECT_NEAR(c.distance_m, std::sqrt(8.0), 1e-15);
  EXPECT_TRUE(c.p_B_on_box.isApprox(Eigen::Vector3d(1, 1, 0), 1e-15));
  const Eigen::Vector3d point(0, 0, 3);
  const SegmentBoxClosest p = ClosestSegmentBox(point, point, Eigen::Vector3d(1, 2, 0.5));
  EXPECT_DOUBLE_EQ(p.distance_m, 2.5);
  EXPECT_TRUE(p.p_B_on_box.isApprox(Eigen::Vector3d(0, 0, 0.5), 1e-15));
}

TEST(ClosestSegmentBoxTest, ASegmentThroughTheBoxTouchesIt) {
  const SegmentBoxClosest c =
      ClosestSegmentBox(Eigen::Vector3d(-3, 0.2, 0.1), Eigen::Vector3d(3, -0.4, 0.3), kUnitHalf);
  EXPECT_EQ(c.distance_m, 0.0);
  EXPECT_LE(c.p_B_on_segment.cwiseAbs().maxCoeff(), 1.0);
}

TEST(ClosestSegmentBoxTest, NoSampleOfTheSegmentIsNearerThanItsAnswer) {
  // Random segments against a flat box: the answer is a point of the segment at its distance,
  // and no point of a dense sampling is nearer.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> coordinate(-1.5, 1.5);
  const Eigen::Vector3d half(0.4, 0.3, 0.05);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector3d a(coordinate(rng), coordinate(rng), coordinate(rng));
    const Eigen::Vector3d b(coordinate(rng), coordinate(rng), coordinate(rng));
    const SegmentBoxClosest c = ClosestSegmentBox(a, b, half);
    const Eigen::Vector3d clamped = c.p_B_on_segment.cwiseMax(-half).cwiseMin(half);
    EXPECT_NEAR((c.p_B_on_segment - clamped).norm(), c.distance_m, 1e-15);
    EXPECT_NEAR(((c.p_B_on_segment - a).cross(b - a)).norm(), 0.0, 1e-12);  // on the line
    double sampled = std::numeric_limits<double>::infinity();
    for (int k = 0; k <= 20000; ++k) {
      const Eigen::Vector3d p = a + (k / 20000.0) * (b - a);
      sampled = std::min(sampled, (p - p.cwiseMax(-half).cwiseMin(half)).norm());
    }
    EXPECT_LE(c.distance_m, sampled + 1e-12) << trial;
    // The distance moves at most as fast as the point: no more than half a sample step lower.
    EXPECT_GE(c.distance_m, sampled - 0.5 * (b - a).norm() / 20000 - 1e-12) << trial;
  }
}

}  // namespace
}  // namespace ajar::geometry
