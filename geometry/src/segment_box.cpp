#include "ajar/geometry/segment_box.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace ajar::geometry {

// The squared distance of a + t d to the box, f(t) = sum_i (|a_i + t d_i| - h_i)_+^2, is convex
// and, between the parameters where a coordinate crosses a face plane, one quadratic. Each
// piece's minimum is closed-form; the smallest over the pieces is f's. Its minimisers form an
// interval (a piece on which f is constant, when the segment runs parallel to a face): the
// middle of it is taken.
SegmentBoxClosest ClosestSegmentBox(const Eigen::Vector3d& a_B, const Eigen::Vector3d& b_B,
                                    const Eigen::Vector3d& half_size_m) noexcept {
  const Eigen::Vector3d d = b_B - a_B;
  const Eigen::Vector3d& h = half_size_m;
  std::array<double, 8> breaks{};
  int count = 0;
  breaks[count++] = 0;
  for (int i = 0; i < 3; ++i) {
    if (d[i] == 0) continue;
    for (const double face : {-h[i], h[i]}) {
      const double t = (face - a_B[i]) / d[i];
      if (t > 0 && t < 1) breaks[count++] = t;
    }
  }
  breaks[count++] = 1;
  std::sort(breaks.begin(), breaks.begin() + count);

  double best = std::numeric_limits<double>::infinity();
  double t_low = 0, t_high = 0;
  for (int k = 0; k + 1 < count; ++k) {
    const double t0 = breaks[k], t1 = breaks[k + 1];
    if (!(t1 > t0)) continue;  // a repeated break
    const double t_mid = 0.5 * (t0 + t1);
    double A = 0, B = 0, C = 0;  // f = A t^2 + B t + C on this piece
    for (int i = 0; i < 3; ++i) {
      const double x = a_B[i] + t_mid * d[i];
      if (x <= h[i] && x >= -h[i]) continue;
      const double c = a_B[i] - (x > h[i] ? h[i] : -h[i]);
      A += d[i] * d[i];
      B += 2 * c * d[i];
      C += c * c;
    }
    double f, low, high;
    if (A > 0) {
      low = high = std::clamp(-B / (2 * A), t0, t1);
      f = (A * low + B) * low + C;
    } else {
      f = C;  // B is 0 too: only coordinates that do not move are outside
      low = t0;
      high = t1;
    }
    // Rounding in f: values within a relative 1e-12 are the same minimum.
    const bool first = std::isinf(best);
    const double tolerance = first ? 0 : 1e-12 * std::max(best, f);
    if (first || f < best - tolerance) {
      best = f;
      t_low = low;
      t_high = high;
    } else if (f <= best + tolerance) {
      t_low = std::min(t_low, low);
      t_high = std::max(t_high, high);
    }
  }
  SegmentBoxClosest out;
  out.p_B_on_segment = a_B + (0.5 * (t_low + t_high)) * d;
  out.p_B_on_box = out.p_B_on_segment.cwiseMax(-h).cwiseMin(h);
  out.distance_m = (out.p_B_on_segment - out.p_B_on_box).norm();
  return out;
}

}  // namespace ajar::geometry
