// JointTrajectory::RestToRest: hand-worked trapezoids and triangles, synchronised joints, limits
// kept, rest at every waypoint. JointTrajectory::Continuous: one profile through the waypoints.
#include "ajar/geometry/joint_trajectory.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace ajar::geometry {
namespace {

using controller::VectorJ;

VectorJ V(std::initializer_list<double> values) {
  VectorJ v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (const double x : values) v[i++] = x;
  return v;
}

TEST(JointTrajectoryTest, OneJointTrapezoid) {
  // 1 rad at 0.5 rad/s and 1 rad/s^2: 0.5 s ramps covering 0.125 rad each, 1.5 s cruise.
  const JointTrajectory t = JointTrajectory::RestToRest({V({0}), V({1})}, V({0.5}), V({1}));
  ASSERT_EQ(t.times_s().size(), 2u);
  EXPECT_NEAR(t.duration_s(), 2.5, 1e-12);
  VectorJ q, qd;
  t.Evaluate(0.25, &q, &qd);
  EXPECT_NEAR(q[0], 0.5 * 0.25 * 0.25, 1e-12);
  EXPECT_NEAR(qd[0], 0.25, 1e-12);
  t.Evaluate(1.25, &q, &qd);
  EXPECT_NEAR(q[0], 0.5, 1e-12);
  EXPECT_NEAR(qd[0], 0.5, 1e-12);
  t.Evaluate(2.25, &q, &qd);
  EXPECT_NEAR(q[0], 1 - 0.5 * 0.25 * 0.25, 1e-12);
  EXPECT_NEAR(qd[0], 0.25, 1e-12);
  t.Evaluate(3.0, &q, &qd);
  EXPECT_EQ(q[0], 1);
  EXPECT_EQ(qd[0], 0);
  t.Evaluate(-1.0, &q, &qd);
  EXPECT_EQ(q[0], 0);
}

TEST(JointTrajectoryTest, ContinuousGoesThroughTheWaypointsWithoutStopping) {
  // Four equal steps of 0.25 rad at 0.5 rad/s and 1 rad/s^2: in segments, rate 2 /s and
  // acceleration 4 /s^2 over sigma in [0, 4]: ramps of 0.5 s covering 0.5 segment each, the
  // cruise 3 segments in 1.5 s: 2.5 s, as the single 1 rad move (rest to rest: 4 x 1 s).
  const std::vector<VectorJ> line = {V({0}), V({0.25}), V({0.5}), V({0.75}), V({1})};
  const JointTrajectory rest = JointTrajectory::RestToRest(line, V({0.5}), V({1}));
  const JointTrajectory t = JointTrajectory::Continuous(line, V({0.5}), V({1}));
  EXPECT_TRUE(t.continuous());
  EXPECT_FALSE(rest.continuous());
  EXPECT_NEAR(rest.duration_s(), 4 * 2 * std::sqrt(0.25), 1e-12);
  EXPECT_NEAR(t.duration_s(), 2.5, 1e-12);
  ASSERT_EQ(t.times_s().size(), 5u);
  // sigma = 1 at 0.5 + 0.25 s, 2 at 1.25 s, 3 at 1.75 s.
  EXPECT_NEAR(t.times_s()[1], 0.75, 1e-12);
  EXPECT_NEAR(t.times_s()[2], 1.25, 1e-12);
  EXPECT_NEAR(t.times_s()[3], 1.75, 1e-12);
  VectorJ q, qd;
  t.Evaluate(1.25, &q, &qd);  // at a waypoint, at full speed
  EXPECT_NEAR(q[0], 0.5, 1e-12);
  EXPECT_NEAR(qd[0], 0.5, 1e-12);
  t.Evaluate(0.25, &q, &qd);  // in the ramp: sigma = 2 * 0.25^2 = 0.125, a quarter step in
  EXPECT_NEAR(q[0], 0.125 * 0.25, 1e-12);
  EXPECT_NEAR(qd[0], 4 * 0.25 * 0.25, 1e-12);
  t.Evaluate(2.5, &q, &qd);
  EXPECT_EQ(q[0], 1);
  EXPECT_EQ(qd[0], 0);
  // The largest step binds: 0.1 then 0.3 rad at 0.3 rad/s: rate 1 segment/s.
  const JointTrajectory uneven =
      JointTrajectory::Continuous({V({0}), V({0.1}), V({0.4})}, V({0.3}), V({100}));
  for (double time = 0; time < uneven.duration_s(); time += 0.01) {
    uneven.Evaluate(time, &q, &qd);
    EXPECT_LE(std::abs(qd[0]), 0.3 + 1e-12) << time;
  }
  // One segment: the same as rest to rest.
  const JointTrajectory one = JointTrajectory::Continuous({V({0}), V({1})}, V({0.5}), V({1}));
  EXPECT_NEAR(one.duration_s(), 2.5, 1e-12);
}

TEST(JointTrajectoryTest, ShortMoveIsATriangle) {
  // 0.1 rad at 1 rad/s, 1 rad/s^2: full speed needs 1 rad, so accelerate half way: 2 sqrt(0.1) s.
  const JointTrajectory t = JointTrajectory::RestToRest({V({0}), V({-0.1})}, V({1}), V({1}));
  EXPECT_NEAR(t.duration_s(), 2 * std::sqrt(0.1), 1e-12);
  VectorJ q, qd;
  t.Evaluate(std::sqrt(0.1), &q, &qd);
  EXPECT_NEAR(q[0], -0.05, 1e-12);
  EXPECT_NEAR(qd[0], -std::sqrt(0.1), 1e-12);
}

TEST(JointTrajectoryTest, JointsAreSynchronisedAndWithinTheirLimits) {
  // Joint 0 moves 1 rad, joint 1 moves 0.5 rad but is 4x slower: joint 1 sets the pace.
  const VectorJ v = V({1.0, 0.125}), a = V({2.0, 0.5});
  const JointTrajectory t = JointTrajectory::RestToRest({V({0, 0}), V({1, 0.5}), V({1, 0.5}), V({0, 0})}, v, a);
  ASSERT_EQ(t.waypoints().size(), 3u);  // the repeated waypoint is merged
  // Joint 1: 0.5 rad at 0.125 rad/s, 0.5 rad/s^2: ramps 0.25 s, duration 0.5/0.125 + 0.25 = 4.25 s.
  EXPECT_NEAR(t.times_s()[1], 4.25, 1e-12);
  EXPECT_NEAR(t.duration_s(), 8.5, 1e-12);
  VectorJ q, qd, q_prev, qd_prev;
  t.Evaluate(0, &q_prev, &qd_prev);
  const double dt = 1e-3;
  double peak_speed_1 = 0;
  for (double time = dt; time <= t.duration_s() + dt; time += dt) {
    t.Evaluate(time, &q, &qd);
    // On the segment: joint 0 is always twice joint 1 (the straight line of both segments).
    EXPECT_NEAR(q[0], 2 * q[1], 1e-12);
    for (int i = 0; i < 2; ++i) {
      EXPECT_LE(std::abs(qd[i]), v[i] + 1e-12);
      EXPECT_LE(std::abs(qd[i] - qd_prev[i]) / dt, a[i] + 1e-6);
    }
    peak_speed_1 = std::max(peak_speed_1, std::abs(qd[1]));
    q_prev = q;
    qd_prev = qd;
  }
  EXPECT_NEAR(peak_speed_1, 0.125, 1e-12);  // the pacing joint reaches its limit
  t.Evaluate(4.25, &q, &qd);                 // at rest at the middle waypoint
  EXPECT_NEAR(qd.norm(), 0, 1e-12);
  EXPECT_NEAR(q[1], 0.5, 1e-12);
}

TEST(JointTrajectoryTest, RejectsBadInput) {
  EXPECT_THROW(JointTrajectory::RestToRest({}, V({1}), V({1})), std::invalid_argument);
  EXPECT_THROW(JointTrajectory::RestToRest({V({0}), V({1})}, V({0}), V({1})), std::invalid_argument);
  EXPECT_THROW(JointTrajectory::RestToRest({V({0}), V({1})}, V({1}), V({1, 1})), std::invalid_argument);
  EXPECT_THROW(JointTrajectory::RestToRest({V({0}), V({NAN})}, V({1}), V({1})), std::invalid_argument);
}

}  // namespace
}  // namespace ajar::geometry
