// The critical zone around the platform against distances and witness points worked out by hand
// (checked in full, in W: see STYLE.md on FCL issue 171), ur5_mobile.urdf at its ready and a
// folded-back posture, and the no-allocation contract of BaseZone::Distances.
#include "ajar/geometry/base_zone.h"
#include "ajar/geometry/convex_hull.h"

#include <gtest/gtest.h>

#include <memory>

#include "config_problem.h"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "allocation_counter.h"
#include "test_shapes.h"

namespace ajar::geometry {
namespace {

using test_support::kValid;
using test_support::Problem;

using test_support::At;
using test_support::Box;

// Separated and shallow: GJK on the capsule's segment, to its 1e-6 m tolerance. Deep: FCL's EPA,
// depth to 1e-5 m, witness points up to a few 1e-4 m sideways on curved shapes.
constexpr double kTol = 1e-6;
constexpr double kDeepDepthTol = 1e-5;
constexpr double kDeepPointTol = 5e-4;
constexpr double kDeg = M_PI / 180;

// A frame at p whose z axis points along `axis`.
Eigen::Isometry3d Along(const Eigen::Vector3d& p, const Eigen::Vector3d& axis) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis).toRotationMatrix();
  X.translation() = p;
  return X;
}

// A chain of revolute joints j1..jn, every joint at its parent's origin, link li carrying the
// collision elements collisions[i - 1]: at q = 0 every link frame is the base frame, so
// ForwardKinematics with X_WB = the wanted pose puts the shapes there.
KinematicChain TestChain(const std::vector<std::string>& collisions) {
  std::string urdf = "<robot name=\"test\"><link name=\"l0\"/>";
  for (std::size_t i = 1; i <= collisions.size(); ++i) {
    const std::string parent = "l" + std::to_string(i - 1), child = "l" + std::to_string(i);
    urdf += "<joint name=\"j" + std::to_string(i) + "\" type=\"revolute\"><parent link=\"" +
            parent + "\"/><child link=\"" + child + "\"/><axis xyz=\"0 0 1\"/>" +
            "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>" +
            "<link name=\"" + child + "\">" + collisions[i - 1] + "</link>";
  }
  return KinematicChain::FromUrdfString(urdf + "</robot>", "l0",
                                        "l" + std::to_string(collisions.size()), "test.urdf");
}

// One link: a cylinder of radius 0.1 m and length 0.4 m along its z, centred on its frame.
const char kRod[] =
    R"(<collision><geometry><cylinder radius="0.1" length="0.4"/></geometry></collision>)";

// A 1 x 2 x 0.5 m box centred 0.35 m up (x in [-0.5, 0.5], y in [-1, 1], z in [0.1, 0.6]),
// `dx` forward.
PlatformModel BoxPlatform(double dx = 0) {
  PlatformModel platform;
  platform.name = "cart";
  platform.inertial.mass_kg = 50;
  platform.shapes.push_back(Box(1, 2, 0.5));
  platform.shapes[0].X_LS = At(dx, 0, 0.35);
  return platform;
}

// With margin 0.2 and height 0: the zone box x in [-0.7, 0.7], y in [-1.2, 1.2], z in [0, 0.8].
BaseZoneParams BoxZone() {
  BaseZoneParams params;
  params.shape = BaseZoneParams::Shape::kBox;
  params.margin_m = 0.2;
  params.height_m = 0;
  params.first_link = 1;
  return params;
}

// The distance of the single-rod chain's one entry with the rod's frame at X_WL.
ZoneDistance RodDistance(const BaseZone& zone, const Eigen::Isometry3d& X_WL,
                         const Eigen::Isometry3d& X_WP = Eigen::Isometry3d::Identity()) {
  static const KinematicChain chain = TestChain({kRod});
  KinematicsData data(chain);
  ForwardKinematics(chain, X_WL, VectorJ::Zero(1), &data);
  std::array<ZoneDistance, 1> out;
  EXPECT_EQ(zone.Distances(data, X_WP, out.data()), 1);
  return out[0];
}

void ExpectPoint(const Eigen::Vector3d& expected, const Eigen::Vector3d& actual, double tol,
                 const char* what) {
  EXPECT_LT((expected - actual).norm(), tol)
      << what << ": expected " << expected.transpose() << ", got " << actual.transpose();
}

// The header's contract for every entry: n_W unit, p_link - p_zone = distance n_W.
void ExpectConsistent(const ZoneDistance& d, double tol) {
  EXPECT_NEAR(d.n_W.norm(), 1, 1e-12);
  ExpectPoint(d.distance_m * d.n_W, d.p_W_on_link - d.p_W_on_zone, tol, "p_link - p_zone");
}

void ExpectDistance(const ZoneDistance& d, double distance_m, const Eigen::Vector3d& p_W_on_zone,
                    const Eigen::Vector3d& p_W_on_link, const Eigen::Vector3d& n_W, double tol) {
  EXPECT_NEAR(d.distance_m, distance_m, tol);
  ExpectPoint(p_W_on_zone, d.p_W_on_zone, tol, "on the zone");
  ExpectPoint(p_W_on_link, d.p_W_on_link, tol, "on the link");
  ExpectPoint(n_W, d.n_W, tol, "normal");
  ExpectConsistent(d, tol);
}

const Eigen::Vector3d kCos30Sin30(std::cos(30 * kDeg), 0, std::sin(30 * kDeg));

// --- the zone's shape -----------------------------------------------------------------------

TEST(BaseZoneTest, BoxZoneIsTheWidenedBoundingBoxFromTheFloor) {
  const BaseZone zone(TestChain({kRod}), BoxPlatform(), BoxZone());
  const CollisionShape& z = zone.zone_P();
  EXPECT_EQ(z.kind, CollisionShape::Kind::kBox);
  ExpectPoint({1.4, 2.4, 0.8}, z.box_size_m, 1e-15, "size");
  ExpectPoint({0, 0, 0.4}, z.X_LS.translation(), 1e-15, "centre");
  EXPECT_TRUE(z.X_LS.linear().isIdentity(0));

  BaseZoneParams high = BoxZone();
  high.height_m = 1.5;  // an explicit top
  const CollisionShape h = BaseZone(TestChain({kRod}), BoxPlatform(), high).zone_P();  // a copy: the zone is a temporary
  ExpectPoint({1.4, 2.4, 1.5}, h.box_size_m, 1e-15, "size");
  ExpectPoint({0, 0, 0.75}, h.X_LS.translation(), 1e-15, "centre");
}

TEST(BaseZoneTest, BoundingBoxHoldsRotatedCylindersAndSpheres) {
  // A cylinder r = 0.1, l = 0.6 lying along y at (0.2, 0, 0.5): x in [0.1, 0.3], y in [-0.3, 0.3],
  // z in [0.4, 0.6]; a sphere r = 0.05 at (-0.4, 0.1, 0.3). With no margin: x in [-0.45, 0.3],
  // y in [-0.3, 0.3], top 0.6.
  PlatformModel platform;
  platform.name = "mixed";
  platform.shapes.push_back(test_support::Cylinder(0.1, 0.6));
  platform.shapes[0].X_LS = Along({0.2, 0, 0.5}, Eigen::Vector3d::UnitY());
  platform.shapes.push_back(test_support::Sphere(0.05));
  platform.shapes[1].X_LS = At(-0.4, 0.1, 0.3);
  BaseZoneParams params = BoxZone();
  params.margin_m = 0;
  const CollisionShape z = BaseZone(TestChain({kRod}), platform, params).zone_P();  // a copy: the zone is a temporary
  ExpectPoint({0.75, 0.6, 0.6}, z.box_size_m, 1e-15, "size");
  ExpectPoint({-0.075, 0, 0.3}, z.X_LS.translation(), 1e-15, "centre");
}

TEST(BaseZoneTest, CylinderZoneReachesTheFarthestFootprintCorner) {
  // The box 0.1 m forward: footprint x in [-0.4, 0.6], y in [-1, 1]; its farthest corner from
  // P's z axis is (0.6, +-1), sqrt(1.36) away; plus the 0.2 m margin.
  BaseZoneParams params = BoxZone();
  params.shape = BaseZoneParams::Shape::kCylinder;
  params.height_m = 1.0;
  const CollisionShape z = BaseZone(TestChain({kRod}), BoxPlatform(0.1), params).zone_P();  // a copy: the zone is a temporary
  EXPECT_EQ(z.kind, CollisionShape::Kind::kCylinder);
  EXPECT_NEAR(z.radius_m, std::sqrt(1.36) + 0.2, 1e-15);
  EXPECT_NEAR(z.length_m, 1.0, 1e-15);
  ExpectPoint({0, 0, 0.5}, z.X_LS.translation(), 1e-15, "centre");
}

// --- capsules -------------------------------------------------------------------------------

TEST(BaseZoneTest, CapsulesEncloseCylindersBoxesAndSpheres) {
  const Eigen::Isometry3d X_LS = Along({0.1, -0.2, 0.3}, Eigen::Vector3d(1, 2, 2).normalized());
  CollisionShape cylinder = test_support::Cylinder(0.05, 0.3);
  cylinder.X_LS = X_LS;
  const LinkCapsule c = EnclosingCapsule(4, cylinder);
  EXPECT_EQ(c.link_index, 4);
  EXPECT_TRUE(c.X_LC.isApprox(X_LS, 1e-15));
  EXPECT_DOUBLE_EQ(c.radius_m, 0.05);
  EXPECT_DOUBLE_EQ(c.length_m, 0.3);

  CollisionShape sphere = test_support::Sphere(0.07);
  sphere.X_LS = X_LS;
  const LinkCapsule s = EnclosingCapsule(1, sphere);
  EXPECT_TRUE(s.X_LC.isApprox(X_LS, 1e-15));
  EXPECT_DOUBLE_EQ(s.radius_m, 0.07);
  EXPECT_DOUBLE_EQ(s.length_m, 0);

  // A 0.1 x 0.4 x 0.2 box: along its y over 0.4 m, radius half the 0.1 x 0.2 diagonal.
  CollisionShape box = Box(0.1, 0.4, 0.2);
  box.X_LS = X_LS;
  const LinkCapsule b = EnclosingCapsule(2, box);
  EXPECT_NEAR(b.radius_m, std::sqrt(0.05) / 2, 1e-15);
  EXPECT_DOUBLE_EQ(b.length_m, 0.4);
  ExpectPoint(X_LS.linear().col(1), b.X_LC.linear().col(2), 1e-15, "capsule axis");
  ExpectPoint(X_LS.translation(), b.X_LC.translation(), 1e-15, "capsule centre");
  EXPECT_NEAR(b.X_LC.linear().determinant(), 1, 1e-15);
  // Every corner of the box lies within the radius of the segment (on its end caps' rim).
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d p_S(corner & 1 ? 0.05 : -0.05, corner & 2 ? 0.2 : -0.2,
                              corner & 4 ? 0.1 : -0.1);
    const Eigen::Vector3d p_C = b.X_LC.inverse() * (X_LS * p_S);
    const double along = std::clamp(p_C.z(), -b.length_m / 2, b.length_m / 2);
    EXPECT_LE((p_C - Eigen::Vector3d(0, 0, along)).norm(), b.radius_m + 1e-15) << corner;
  }
}

TEST(BaseZoneTest, ChecksTheLinksFromFirstLinkThatHaveShapes) {
  const std::string sphere =
      R"(<collision><geometry><sphere radius="0.05"/></geometry></collision>)";
  const KinematicChain chain = TestChain({kRod, "", sphere});
  const BaseZone all(chain, BoxPlatform(), BoxZone());
  EXPECT_EQ(all.num_links(), 2);  // l1 and l3; l2 has no shape
  ASSERT_EQ(all.capsules().size(), 2u);
  EXPECT_EQ(all.capsules()[0].link_index, 1);
  EXPECT_EQ(all.capsules()[1].link_index, 3);
  BaseZoneParams from_2 = BoxZone();
  from_2.first_link = 2;
  const BaseZone last(chain, BoxPlatform(), from_2);
  EXPECT_EQ(last.num_links(), 1);
  KinematicsData data(chain);
  ForwardKinematics(chain, At(0, 0, 1.5), VectorJ::Zero(3), &data);
  std::array<ZoneDistance, 2> out;
  ASSERT_EQ(all.Distances(data, Eigen::Isometry3d::Identity(), out.data()), 2);
  EXPECT_EQ(out[0].link_index, 1);
  EXPECT_NEAR(out[0].distance_m, 1.5 - 0.2 - 0.1 - 0.8, kTol);  // the rod's lower end cap
  EXPECT_EQ(out[1].link_index, 3);
  EXPECT_NEAR(out[1].distance_m, 1.5 - 0.05 - 0.8, kTol);
}

TEST(BaseZoneTest, ALinkWithSeveralShapesReportsItsNearest) {
  // A rod and, 0.5 m below its centre along the link's z, a sphere r = 0.05.
  const KinematicChain chain = TestChain(
      {std::string(kRod) +
       R"(<collision><origin xyz="0 0 -0.5"/><geometry><sphere radius="0.05"/></geometry></collision>)"});
  const BaseZone zone(chain, BoxPlatform(), BoxZone());
  EXPECT_EQ(zone.num_links(), 1);
  EXPECT_EQ(zone.capsules().size(), 2u);
  KinematicsData data(chain);
  ForwardKinematics(chain, At(0.2, 0.1, 1.5), VectorJ::Zero(1), &data);
  ZoneDistance d;
  ASSERT_EQ(zone.Distances(data, Eigen::Isometry3d::Identity(), &d), 1);
  // The sphere's centre at z = 1.0: 0.2 above the zone's top, 0.15 from its surface.
  ExpectDistance(d, 0.15, {0.2, 0.1, 0.8}, {0.2, 0.1, 0.95}, Eigen::Vector3d::UnitZ(), kTol);
}

// --- distances to a box zone ----------------------------------------------------------------

TEST(BaseZoneTest, CapsuleAboveTheZone) {
  const BaseZone zone(TestChain({kRod}), BoxPlatform(), BoxZone());
  // The rod tilted 30 deg from horizontal in x-z, centre (0.1, 0.3, 1.2): its lower segment end
  // (0.1 - 0.2 cos 30, 0.3, 1.1), 0.3 above the zone's top (0.8); minus the radius: 0.2.
  const double x = 0.1 - 0.2 * std::cos(30 * kDeg);
  const ZoneDistance d = RodDistance(zone, Along({0.1, 0.3, 1.2}, kCos30Sin30));
  EXPECT_EQ(d.link_index, 1);
  ExpectDistance(d, 0.2, {x, 0.3, 0.8}, {x, 0.3, 1.0}, Eigen::Vector3d::UnitZ(), kTol);
}

TEST(BaseZoneTest, CapsuleBesideTheZone) {
  const BaseZone zone(TestChain({kRod}), BoxPlatform(), BoxZone());
  // Tilted 30 deg from vertical in x-z, centre (1.0, 0.5, 0.5): its segment's end nearest the
  // zone's +x face (x = 0.7) is (0.9, 0.5, 0.5 - 0.2 cos 30): 0.2 away, 0.1 after the radius.
  const double z = 0.5 - 0.2 * std::cos(30 * kDeg);
  const ZoneDistance d =
      RodDistance(zone, Along({1.0, 0.5, 0.5}, {std::sin(30 * kDeg), 0, std::cos(30 * kDeg)}));
  ExpectDistance(d, 0.1, {0.7, 0.5, z}, {0.8, 0.5, z}, Eigen::Vector3d::UnitX(), kTol);
}

TEST(BaseZoneTest, CapsuleOffTheZonesTopCorner) {
  const BaseZone zone(TestChain({kRod}), BoxPlatform(), BoxZone());
  // The rod along (1, 1, 1)/sqrt(3), its lower segment end 0.3 m out from the corner
  // (0.7, 1.2, 0.8) along the same direction: the nearest zone point is the corner.
  const Eigen::Vector3d u = Eigen::Vector3d(1, 1, 1).normalized();
  const Eigen::Vector3d corner(0.7, 1.2, 0.8);
  const ZoneDistance d = RodDistance(zone, Along(corner + 0.5 * u, u));
  ExpectDistance(d, 0.2, corner, corner + 0.2 * u, u, kTol);
}

TEST(BaseZoneTest, ShallowPenetrationIsExactAndAllocationFree) {
  const BaseZone zone(TestChain({kRod}), BoxPlatform(), BoxZone());
  // As above the zone, 0.25 lower: the segment's lower end 0.05 above the top, the capsule 0.05
  // into the zone. The link's point deepest inside is 0.05 below the top, the zone's point where
  // it comes out on the top face; moving the link by their difference makes them touch.
  const double x = 0.1 - 0.2 * std::cos(30 * kDeg);
  const ZoneDistance d = RodDistance(zone, Along({0.1, 0.3, 0.95}, kCos30Sin30));
  ExpectDistance(d, -0.05, {x, 0.3, 0.8}, {x, 0.3, 0.75}, Eigen::Vector3d::UnitZ(), kTol);
}

TEST(BaseZoneTest, DeepPenetrationIsMinusTheDepth) {
  const BaseZone zone(TestChain({kRod}), BoxPlatform(), BoxZone());
  // Upright at (0.2, 0.3, 0.75): the segment z in [0.55, 0.95] crosses the top (0.8); the
  // capsule's bottom (z = 0.45) is 0.35 below it. Every side face is farther (+x: 0.7 - 0.1).
  const ZoneDistance d = RodDistance(zone, At(0.2, 0.3, 0.75));
  EXPECT_NEAR(d.distance_m, -0.35, kDeepDepthTol);
  ExpectPoint({0.2, 0.3, 0.8}, d.p_W_on_zone, kDeepPointTol, "on the zone");
  ExpectPoint({0.2, 0.3, 0.45}, d.p_W_on_link, kDeepPointTol, "on the link");
  ExpectPoint(Eigen::Vector3d::UnitZ(), d.n_W, 1e-3, "normal");
  ExpectConsistent(d, kDeepDepthTol);
}

TEST(BaseZoneTest, PenetrationIsContinuousWhereTheSegmentMeetsTheZone) {
  // Upright at (0.2, 0.3, z): the segment's bottom at z - 0.2 reaches the top (0.8) at z = 1.0,
  // where the shallow path hands over to the deep one: distance -(1.1 - z) on both sides.
  const BaseZone zone(TestChain({kRod}), BoxPlatform(), BoxZone());
  for (const double z : {1.001, 1.0000011, 0.9999989, 0.999}) {
    SCOPED_TRACE(z);
    const ZoneDistance d = RodDistance(zone, At(0.2, 0.3, z));
    EXPECT_NEAR(d.distance_m, z - 1.1, kDeepDepthTol);
    ExpectPoint(Eigen::Vector3d::UnitZ(), d.n_W, 1e-3, "normal");
  }
}

// --- a cylinder zone, a moving platform -------------------------------------------------------

TEST(BaseZoneTest, CapsuleBesideAndAboveACylinderZone) {
  BaseZoneParams params = BoxZone();
  params.shape = BaseZoneParams::Shape::kCylinder;
  params.height_m = 1.0;
  const BaseZone zone(TestChain({kRod}), BoxPlatform(0.1), params);
  const double R = std::sqrt(1.36) + 0.2;
  // Lying radially along u (30 deg from x) at z = 0.5, its segment's inner end 1.8 m out.
  const Eigen::Vector3d u(std::cos(30 * kDeg), std::sin(30 * kDeg), 0);
  const Eigen::Vector3d up(0, 0, 0.5);
  ExpectDistance(RodDistance(zone, Along(2.0 * u + up, u)), 1.8 - R - 0.1, R * u + up, 1.7 * u + up,
                 u, kTol);
  // Tilted over the top (z = 1): the lower segment end at (0.3 - 0.2 cos 30, 0.2, 1.25).
  const double x = 0.3 - 0.2 * std::cos(30 * kDeg);
  ExpectDistance(RodDistance(zone, Along({0.3, 0.2, 1.35}, kCos30Sin30)), 0.15, {x, 0.2, 1.0},
                 {x, 0.2, 1.15}, Eigen::Vector3d::UnitZ(), kTol);
}

TEST(BaseZoneTest, ZoneMovesWithThePlatform) {
  // The platform turned 90 deg (its y along -x of W) and moved to (5, -2, 0). The cases above, in
  // P, carried along: the same distances, every point and normal mapped by X_WP.
  const BaseZone zone(TestChain({kRod}), BoxPlatform(), BoxZone());
  Eigen::Isometry3d X_WP = At(5, -2, 0);
  X_WP.rotate(Eigen::AngleAxisd(90 * kDeg, Eigen::Vector3d::UnitZ()));
  const Eigen::Matrix3d& R_WP = X_WP.linear();
  const double x = 0.1 - 0.2 * std::cos(30 * kDeg);
  ExpectDistance(RodDistance(zone, X_WP * Along({0.1, 0.3, 1.2}, kCos30Sin30), X_WP), 0.2,
                 X_WP * Eigen::Vector3d(x, 0.3, 0.8), X_WP * Eigen::Vector3d(x, 0.3, 1.0),
                 Eigen::Vector3d::UnitZ(), kTol);
  const double z = 0.5 - 0.2 * std::cos(30 * kDeg);
  const Eigen::Vector3d tilt(std::sin(30 * kDeg), 0, std::cos(30 * kDeg));
  ExpectDistance(RodDistance(zone, X_WP * Along({1.0, 0.5, 0.5}, tilt), X_WP), 0.1,
                 X_WP * Eigen::Vector3d(0.7, 0.5, z), X_WP * Eigen::Vector3d(0.8, 0.5, z),
                 R_WP * Eigen::Vector3d::UnitX(), kTol);
  // A rod placed in W by the turned zone's side, which P's y = 1.2 puts at W's x = 5 - 1.2 = 3.8:
  // level, 30 deg off W's y, centre (2.8, -2, 0.5); its segment's end nearest the side is
  // (2.9, -2 + 0.2 cos 30, 0.5), 0.9 from it, 0.8 after the radius.
  const double y = -2 + 0.2 * std::cos(30 * kDeg);
  ExpectDistance(
      RodDistance(zone, Along({2.8, -2, 0.5}, {std::sin(30 * kDeg), std::cos(30 * kDeg), 0}), X_WP),
      0.8, {3.8, y, 0.5}, {3.0, y, 0.5}, -Eigen::Vector3d::UnitX(), kTol);
}

// --- a capsule zone ----------------------------------------------------------------------------

// On BoxPlatform() with margin 0.2: the box (1 x 2 x 0.5 m, centre (0, 0, 0.35)) enclosed along
// its longest axis, y: the segment from (0, -1, 0.35) to (0, 1, 0.35), radius half the x-z
// cross-section's diagonal, sqrt(1.25) / 2, plus 0.2.
BaseZoneParams CapsuleZone() {
  BaseZoneParams params = BoxZone();
  params.shape = BaseZoneParams::Shape::kCapsule;
  return params;
}
const double kCapsuleZoneRadius = std::sqrt(1.25) / 2 + 0.2;

TEST(BaseZoneTest, CapsuleZoneEnclosesThePlatformAlongItsLongestAxis) {
  const BaseZone zone(TestChain({kRod}), BoxPlatform(), CapsuleZone());
  ASSERT_TRUE(zone.capsule_P().has_value());
  const LinkCapsule c = *zone.capsule_P();
  EXPECT_NEAR(c.radius_m, kCapsuleZoneRadius, 1e-15);
  EXPECT_NEAR(c.length_m, 2, 1e-15);
  ExpectPoint({0, 0, 0.35}, c.X_LC.translation(), 1e-15, "centre");
  ExpectPoint(Eigen::Vector3d::UnitY(), c.X_LC.linear().col(2).cwiseAbs(), 1e-15, "axis");
  // For a collision world: a cylinder over the segment and a sphere at each end.
  const std::vector<CollisionShape>& shapes = zone.zone_shapes_P();
  ASSERT_EQ(shapes.size(), 3u);
  EXPECT_EQ(shapes[0].kind, CollisionShape::Kind::kCylinder);
  EXPECT_NEAR(shapes[0].radius_m, kCapsuleZoneRadius, 1e-15);
  EXPECT_NEAR(shapes[0].length_m, 2, 1e-15);
  for (const int i : {1, 2}) {
    EXPECT_EQ(shapes[i].kind, CollisionShape::Kind::kSphere);
    EXPECT_NEAR(shapes[i].radius_m, kCapsuleZoneRadius, 1e-15);
    EXPECT_NEAR(std::abs(shapes[i].X_LS.translation().y()), 1, 1e-15);
    EXPECT_NEAR(shapes[i].X_LS.translation().z(), 0.35, 1e-15);
  }
  EXPECT_FALSE(BaseZone(TestChain({kRod}), BoxPlatform(), BoxZone()).capsule_P().has_value());
  // Raised: the box's top at height_m 1.1, so z in [0.1, 1.1]: still along y, its centre 0.6 up,
  // its radius half of hypot(1, 1) plus the margin.
  BaseZoneParams high = CapsuleZone();
  high.height_m = 1.1;
  const LinkCapsule h = *BaseZone(TestChain({kRod}), BoxPlatform(), high).capsule_P();
  EXPECT_NEAR(h.radius_m, std::sqrt(2.0) / 2 + 0.2, 1e-15);
  ExpectPoint({0, 0, 0.6}, h.X_LC.translation(), 1e-15, "centre");
}

TEST(BaseZoneTest, CapsuleAboveBesideAndOffTheEndOfACapsuleZone) {
  const BaseZone zone(TestChain({kRod}), BoxPlatform(), CapsuleZone());
  const double R = kCapsuleZoneRadius;
  // Upright over the segment at (0, 0.3, 1.5): its lower end (0, 0.3, 1.3) is 0.95 above the
  // zone's segment; minus the zone's radius and the rod's 0.1.
  ExpectDistance(RodDistance(zone, At(0, 0.3, 1.5)), 0.95 - R - 0.1, {0, 0.3, 0.35 + R},
                 {0, 0.3, 1.2}, Eigen::Vector3d::UnitZ(), kTol);
  // Lying along y beyond the +y end, centre (0, 2.5, 0.35): its segment's near end (0, 2.3, 0.35)
  // is 1.3 from the zone segment's end (0, 1, 0.35).
  ExpectDistance(RodDistance(zone, Along({0, 2.5, 0.35}, Eigen::Vector3d::UnitY())), 1.3 - R - 0.1,
                 {0, 1 + R, 0.35}, {0, 2.2, 0.35}, Eigen::Vector3d::UnitY(), kTol);
  // Along u = (1, 1, 0) / sqrt(2) out of the +y end: the segment's near end 0.8 from the end, the
  // round cap's nearest point R along u (a box zone's corner would be elsewhere).
  const Eigen::Vector3d u = Eigen::Vector3d(1, 1, 0).normalized();
  const Eigen::Vector3d end(0, 1, 0.35);
  ExpectDistance(RodDistance(zone, Along(end + 1.0 * u, u)), 0.8 - R - 0.1, end + R * u,
                 end + 0.7 * u, u, kTol);
}

// --- a zone from the platform's own shapes -----------------------------------------------------

// On BoxPlatform() with margin 0.2: the box x in [-0.5, 0.5], y in [-1, 1], z in [0.1, 0.6] and
// every point within 0.2 of it (round edges and corners, no floor).
BaseZoneParams PlatformZone() {
  BaseZoneParams params = BoxZone();
  params.shape = BaseZoneParams::Shape::kPlatform;
  return params;
}

TEST(BaseZoneTest, PlatformZoneIsTheShapesGrownByTheMargin) {
  PlatformModel platform = BoxPlatform();
  platform.shapes.push_back(test_support::Sphere(0.1));
  platform.shapes[1].X_LS = At(0, 0, 0.9);
  const BaseZone zone(TestChain({kRod}), platform, PlatformZone());
  EXPECT_FALSE(zone.capsule_P().has_value());
  const std::vector<CollisionShape>& shapes = zone.zone_shapes_P();
  ASSERT_EQ(shapes.size(), 2u);
  EXPECT_EQ(shapes[0].kind, CollisionShape::Kind::kBox);
  ExpectPoint({1.4, 2.4, 0.9}, shapes[0].box_size_m, 1e-15, "grown box");
  ExpectPoint({0, 0, 0.35}, shapes[0].X_LS.translation(), 1e-15, "box centre");
  EXPECT_EQ(shapes[1].kind, CollisionShape::Kind::kSphere);
  EXPECT_NEAR(shapes[1].radius_m, 0.3, 1e-15);
  ExpectPoint({0, 0, 0.9}, shapes[1].X_LS.translation(), 1e-15, "sphere centre");

  // Upright over the sphere at (0, 0, 1.6): its segment's lower end (0, 0, 1.4) is 0.4 above the
  // sphere's top (1.0); minus the margin and the rod's radius: 0.1 (the box's top, 0.6, is 0.8
  // below the segment: farther).
  ExpectDistance(RodDistance(zone, At(0, 0, 1.6)), 0.1, {0, 0, 1.2}, {0, 0, 1.3},
                 Eigen::Vector3d::UnitZ(), kTol);
}

// A mesh hull on the platform enters the platform zone as the box around it in its own frame:
// the hull of a tetrahedron with corners (0, 0, 0), (0.4, 0, 0), (0, 0.2, 0), (0, 0, 0.1),
// placed at (1, 0, 0), is the box [0, 0.4] x [0, 0.2] x [0, 0.1] there, grown by 0.2.
TEST(BaseZoneTest, APlatformMeshHullEntersThePlatformZoneAsItsBox) {
  PlatformModel platform = BoxPlatform();
  CollisionShape hull;
  hull.kind = CollisionShape::Kind::kConvex;
  hull.hull = std::make_shared<const ConvexHull>(ComputeConvexHull(
      {{0, 0, 0}, {0.4, 0, 0}, {0, 0.2, 0}, {0, 0, 0.1}}));
  hull.X_LS = At(1, 0, 0);
  platform.shapes.push_back(hull);
  const BaseZone zone(TestChain({kRod}), platform, PlatformZone());
  const std::vector<CollisionShape>& shapes = zone.zone_shapes_P();
  ASSERT_EQ(shapes.size(), 2u);
  EXPECT_EQ(shapes[1].kind, CollisionShape::Kind::kBox);
  ExpectPoint({0.8, 0.6, 0.5}, shapes[1].box_size_m, 1e-12, "grown box");
  ExpectPoint({1.2, 0.1, 0.05}, shapes[1].X_LS.translation(), 1e-12, "box centre");
}

TEST(BaseZoneTest, CapsuleNearAPlatformZone) {
  const BaseZone zone(TestChain({kRod}), BoxPlatform(), PlatformZone());
  // Over the top face, as for the box zone (whose top is the shapes' top plus the margin, 0.8):
  // upright at (0.2, 0.3, 1.2), the segment's lower end 0.4 above the box, 0.1 after the margin
  // and the radius.
  ExpectDistance(RodDistance(zone, At(0.2, 0.3, 1.2)), 0.1, {0.2, 0.3, 0.8}, {0.2, 0.3, 0.9},
                 Eigen::Vector3d::UnitZ(), kTol);
  // Off the box's top corner (0.5, 1, 0.6) along u = (1, 1, 1) / sqrt(3), the segment's lower
  // end 0.5 out: 0.5 - 0.2 - 0.1; the grown zone's point 0.2 out along u (rounded, where the box
  // zone has its corner at (0.7, 1.2, 0.8), 0.2 sqrt(3) out).
  const Eigen::Vector3d u = Eigen::Vector3d(1, 1, 1).normalized();
  const Eigen::Vector3d corner(0.5, 1, 0.6);
  ExpectDistance(RodDistance(zone, Along(corner + 0.7 * u, u)), 0.2, corner + 0.2 * u,
                 corner + 0.4 * u, u, kTol);
  // Below the box (no floor in this zone): upright at (0, 0, -0.45), its segment's top end 0.35
  // under the box's bottom.
  ExpectDistance(RodDistance(zone, At(0, 0, -0.45)), 0.05,
                 {0, 0, -0.1}, {0, 0, -0.15}, -Eigen::Vector3d::UnitZ(), kTol);
  // Shallow: upright at (0.2, 0.3, 0.95), the segment's end 0.15 above the box, the rod 0.15 into
  // the zone.
  ExpectDistance(RodDistance(zone, At(0.2, 0.3, 0.95)), -0.15, {0.2, 0.3, 0.8}, {0.2, 0.3, 0.65},
                 Eigen::Vector3d::UnitZ(), kTol);
  // Deep, as DeepPenetrationIsMinusTheDepth: upright at (0.2, 0.3, 0.75), the segment into the
  // box; the rod's bottom (0.45) 0.35 below the grown top (0.8).
  const ZoneDistance d = RodDistance(zone, At(0.2, 0.3, 0.75));
  EXPECT_NEAR(d.distance_m, -0.35, kDeepDepthTol);
  ExpectPoint({0.2, 0.3, 0.8}, d.p_W_on_zone, kDeepPointTol, "on the zone");
  ExpectPoint({0.2, 0.3, 0.45}, d.p_W_on_link, kDeepPointTol, "on the link");
  ExpectPoint(Eigen::Vector3d::UnitZ(), d.n_W, 1e-3, "normal");
  ExpectConsistent(d, kDeepDepthTol);
}

// --- ur5_mobile.urdf ------------------------------------------------------------------------

const std::string kUr5Path = std::string(AJAR_SOURCE_DIR) + "/worlds/robots/ur5_mobile.urdf";

struct Ur5 {
  KinematicChain chain = KinematicChain::FromUrdfFile(kUr5Path, "base_link", "grasp_point");
  PlatformModel platform = ReadPlatform(kUr5Path, "mobile_base", "base_link");
};

// The file's ready posture, deg.
VectorJ Ur5Ready() {
  VectorJ q(6);
  q << -21, -104, 95, 9, 69, 0;
  return q * kDeg;
}

// The platform turned 30 deg at (1, 2) on the floor.
Eigen::Isometry3d SomePlatformPose() {
  Eigen::Isometry3d X_WP = At(1, 2, 0);
  X_WP.rotate(Eigen::AngleAxisd(30 * kDeg, Eigen::Vector3d::UnitZ()));
  return X_WP;
}

// The zone: the 0.60 x 0.50 x 0.36 m base (z in [0.02, 0.38]) widened by 0.10 m: x in
// [-0.4, 0.4], y in [-0.35, 0.35], z in [0, 0.48].
BaseZoneParams Ur5Zone(int first_link) {
  BaseZoneParams params;
  params.shape = BaseZoneParams::Shape::kBox;
  params.margin_m = 0.10;
  params.height_m = 0;
  params.first_link = first_link;
  return params;
}

TEST(BaseZoneUr5Test, ReadyPostureIsClearOfTheZone) {
  const Ur5 ur5;
  const BaseZone zone(ur5.chain, ur5.platform, Ur5Zone(3));
  ExpectPoint({0.8, 0.7, 0.48}, zone.zone_P().box_size_m, 1e-15, "zone size");
  ASSERT_EQ(zone.num_links(), 4);  // forearm, wrist 1, wrist 2, wrist 3 with the hand
  const Eigen::Isometry3d X_WP = SomePlatformPose();
  KinematicsData data(ur5.chain);
  ForwardKinematics(ur5.chain, X_WP * ur5.platform.X_PA, Ur5Ready(), &data);
  std::array<ZoneDistance, 4> out;
  ASSERT_EQ(zone.Distances(data, X_WP, out.data()), 4);
  for (int i = 0; i < 4; ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(out[static_cast<std::size_t>(i)].link_index, 3 + i);
    EXPECT_GT(out[static_cast<std::size_t>(i)].distance_m, 0.3);
    ExpectConsistent(out[static_cast<std::size_t>(i)], kTol);
  }
  const Eigen::Isometry3d X_PW = X_WP.inverse();
  const Eigen::Vector3d up = X_WP.linear() * Eigen::Vector3d::UnitZ();
  // The forearm rises from the elbow, which is over the zone's top: its end cap's bottom is the
  // nearest point, r = 0.05 below the elbow.
  const Eigen::Vector3d elbow_P = X_PW * data.X_WL[3].translation();
  ExpectDistance(out[0], elbow_P.z() - 0.48 - 0.05,
                 X_WP * Eigen::Vector3d(elbow_P.x(), elbow_P.y(), 0.48),
                 X_WP * (elbow_P - Eigen::Vector3d(0, 0, 0.05)), up, kTol);
  // Wrist 2 hangs straight down in front of the zone (x > 0.4): its segment's lower end
  // (0.047325 + 0.06 m along its z) is nearest the zone's top front edge (x = 0.4, z = 0.48).
  const Eigen::Vector3d low_P = X_PW * (data.X_WL[5] * Eigen::Vector3d(0, 0, 0.107325));
  const Eigen::Vector3d edge_P(0.4, low_P.y(), 0.48);
  const Eigen::Vector3d n_P = (low_P - edge_P).normalized();
  ExpectDistance(out[2], (low_P - edge_P).norm() - 0.045, X_WP * edge_P,
                 X_WP * (low_P - 0.045 * n_P), X_WP.linear() * n_P, kTol);
}

TEST(BaseZoneUr5Test, TheUpperArmClearsOnlyAZoneBelowItsShoulder) {
  // The upper arm's capsule reaches 0.06 m below the lift axis (d1 = 0.089159 m above the 0.38 m
  // mount) in every posture: inside a zone up to 0.48 m, 0.009159 m clear of one up to 0.40 m
  // when the lift axis point is over the platform, as at the ready posture.
  const Ur5 ur5;
  const Eigen::Isometry3d X_WP = SomePlatformPose();
  KinematicsData data(ur5.chain);
  ForwardKinematics(ur5.chain, X_WP * ur5.platform.X_PA, Ur5Ready(), &data);
  std::array<ZoneDistance, 5> out;
  ASSERT_EQ(BaseZone(ur5.chain, ur5.platform, Ur5Zone(2)).Distances(data, X_WP, out.data()), 5);
  EXPECT_EQ(out[0].link_index, 2);
  EXPECT_NEAR(out[0].distance_m, 0.38 + 0.089159 - 0.06 - 0.48, kTol);
  BaseZoneParams low = Ur5Zone(2);
  low.height_m = 0.40;
  ASSERT_EQ(BaseZone(ur5.chain, ur5.platform, low).Distances(data, X_WP, out.data()), 5);
  EXPECT_NEAR(out[0].distance_m, 0.009159, kTol);
}

TEST(BaseZoneUr5Test, FoldedBackOverThePlatformIsInside) {
  // Turned round (pan 175 deg), the upper arm 35 deg above the horizontal and the elbow at 125 deg:
  // the forearm points straight down over the back of the platform, from z = 0.71 m to 0.32 m.
  const Ur5 ur5;
  const BaseZone zone(ur5.chain, ur5.platform, Ur5Zone(3));
  VectorJ q(6);
  q << 175, -35, 125, 0, 90, 0;
  q *= kDeg;
  const Eigen::Isometry3d X_WP = SomePlatformPose();
  KinematicsData data(ur5.chain);
  ForwardKinematics(ur5.chain, X_WP * ur5.platform.X_PA, q, &data);
  std::array<ZoneDistance, 4> out;
  ASSERT_EQ(zone.Distances(data, X_WP, out.data()), 4);
  for (const ZoneDistance& d : out) {
    SCOPED_TRACE(d.link_index);
    EXPECT_LT(d.distance_m, -0.05);
    ExpectConsistent(d, kDeepDepthTol);
    // Out of the zone the shortest way, which is up or out of a side: never down.
    EXPECT_GT(d.n_W.z(), -1e-6);
  }
}

// --- parameters and allocation ---------------------------------------------------------------

TEST(BaseZoneTest, ValidatesItsParameters) {
  EXPECT_EQ(BoxZone().Validate(), kValid);
  BaseZoneParams p = BoxZone();
  p.margin_m = -1;
  EXPECT_EQ(p.Validate(), Problem("margin_m", "-1", "a finite value >= 0"));
  p = BoxZone();
  p.height_m = std::nan("");
  EXPECT_EQ(p.Validate(), Problem("height_m", "nan", "a finite value >= 0"));
  p = BoxZone();
  p.first_link = -1;
  EXPECT_EQ(p.Validate(), Problem("first_link", "-1", "an integer >= 0"));
  p = BoxZone();
  p.shape = static_cast<BaseZoneParams::Shape>(7);
  EXPECT_EQ(p.Validate(), Problem("shape", "7", "kBox, kCylinder, kCapsule or kPlatform"));
  p = PlatformZone();
  EXPECT_EQ(p.Validate(), kValid);
  p.height_m = 0.9;
  EXPECT_EQ(p.Validate(), Problem("height_m", "0.9",
                                  "0 with shape platform (that zone follows the platform's shapes)"));
  p = CapsuleZone();
  p.height_m = 0.9;  // a capsule zone may be raised
  EXPECT_EQ(p.Validate(), kValid);
}

// Expects the constructor to throw (ConfigError for what Validate() rejects, std::invalid_argument
// for parameters that do not fit the robot) with `part` in its message.
void ExpectRejected(const KinematicChain& chain, const PlatformModel& platform,
                    const BaseZoneParams& params, const std::string& part) {
  try {
    BaseZone zone(chain, platform, params);
    ADD_FAILURE() << "no exception";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.problem(), *params.Validate());
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(params.Validate(), kValid);
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST(BaseZoneTest, RejectsWhatCannotMakeAZone) {
  const KinematicChain rod = TestChain({kRod});
  BaseZoneParams p = BoxZone();
  p.margin_m = -1;
  ExpectRejected(rod, BoxPlatform(), p,
                 "BaseZone: field 'margin_m': expected a finite value >= 0, got -1");
  p = BoxZone();
  p.first_link = 2;
  ExpectRejected(rod, BoxPlatform(), p,
                 "first_link must be at most the chain's last link 1, got 2");
  p = BoxZone();
  p.height_m = 0.5;  // the box's top is 0.6
  ExpectRejected(rod, BoxPlatform(), p, "height_m 0.5 is below the top of platform 'cart' (0.6 m)");
  PlatformModel bare = BoxPlatform();
  bare.shapes.clear();
  ExpectRejected(rod, bare, BoxZone(), "platform 'cart' has no collision shape");
  ExpectRejected(TestChain({""}), BoxPlatform(), BoxZone(),
                 "no collision shape on chain links 1..1");
}

TEST(BaseZoneTest, DistancesAllocateNothingUnlessASegmentEntersTheZone) {
  const Ur5 ur5;
  const BaseZone zone(ur5.chain, ur5.platform, Ur5Zone(3));
  const BaseZone cylinder(ur5.chain, ur5.platform, [] {
    BaseZoneParams p = Ur5Zone(3);
    p.shape = BaseZoneParams::Shape::kCylinder;
    return p;
  }());
  const BaseZone rod_zone(TestChain({kRod}), BoxPlatform(), BoxZone());
  const BaseZone capsule(ur5.chain, ur5.platform, [] {
    BaseZoneParams p = Ur5Zone(3);
    p.shape = BaseZoneParams::Shape::kCapsule;
    return p;
  }());
  const BaseZone own(ur5.chain, ur5.platform, [] {
    BaseZoneParams p = Ur5Zone(3);
    p.shape = BaseZoneParams::Shape::kPlatform;
    return p;
  }());
  const KinematicChain rod = TestChain({kRod});
  const Eigen::Isometry3d X_WP = SomePlatformPose();
  KinematicsData data(ur5.chain);
  KinematicsData rod_data(rod);
  const VectorJ q = Ur5Ready();
  const VectorJ q_rod = VectorJ::Zero(1);
  std::array<ZoneDistance, 4> out;
  double sum = 0;

  test_support::AllocationCounter counter;
  for (int cycle = 0; cycle < 10; ++cycle) {
    ForwardKinematics(ur5.chain, X_WP * ur5.platform.X_PA, q, &data);
    sum += zone.Distances(data, X_WP, out.data());
    sum += cylinder.Distances(data, X_WP, out.data());
    sum += capsule.Distances(data, X_WP, out.data());
    sum += own.Distances(data, X_WP, out.data());
    // A shallow penetration (the capsule 0.05 m in, its segment clear) takes the same path.
    ForwardKinematics(rod, Along({0.1, 0.3, 0.95}, kCos30Sin30), q_rod, &rod_data);
    sum += rod_zone.Distances(rod_data, Eigen::Isometry3d::Identity(), out.data());
    sum += out[0].distance_m;
  }
  EXPECT_EQ(counter.Stop(), 0);
  EXPECT_NEAR(sum, 10 * (4 + 4 + 4 + 4 + 1 - 0.05), 1e-6);

  // The segment inside the zone: FCL 0.7's signed distance (libccd) allocates. If this starts to
  // count 0, FCL changed: update base_zone.h.
  ForwardKinematics(rod, At(0.2, 0.3, 0.75), q_rod, &rod_data);
  if (test_support::CountsAllocations()) {
    test_support::AllocationCounter deep;
    rod_zone.Distances(rod_data, Eigen::Isometry3d::Identity(), out.data());
    EXPECT_GT(deep.Stop(), 0);
  }
}

}  // namespace
}  // namespace ajar::geometry
