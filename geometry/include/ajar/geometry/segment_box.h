#pragma once
// The exact closest points of a line segment and a solid box: the arm's capsules against a box
// zone every control cycle (a closed form where FCL's GJK iterates to its tolerance).
#include <Eigen/Core>

namespace ajar::geometry {

struct SegmentBoxClosest {
  double distance_m = 0;  ///< 0 when the segment touches or enters the box
  Eigen::Vector3d p_B_on_segment = Eigen::Vector3d::Zero();  ///< in the box frame B
  Eigen::Vector3d p_B_on_box = Eigen::Vector3d::Zero();      ///< the box point nearest it
};

/// The segment from a_B to b_B against the box centred at B's origin with half sizes
/// half_size_m along B's axes. Where the nearest segment points are a stretch (a segment parallel
/// to a face), the middle of that stretch.
SegmentBoxClosest ClosestSegmentBox(const Eigen::Vector3d& a_B, const Eigen::Vector3d& b_B,
                                    const Eigen::Vector3d& half_size_m) noexcept;

}  // namespace ajar::geometry
