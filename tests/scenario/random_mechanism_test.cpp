// Random mechanisms: the portable generator, reproducible draws within the documented ranges, the
// first guess on its cap, the force bound, and the YAML a user pastes into a world file.
#include "ajar/scenario/random_mechanism.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>

#include "ajar/config/world_file.h"
#include "ajar/robot/start_grasp.h"
#include "test_worlds.h"

namespace ajar::scenario {

using config::LoadWorldFile;
using config::MechanismSpec;
using config::WorldSpec;
using robot::SolveStartGrasp;
using robot::StartGraspSeed;
using robot::StartGraspTarget;
using config::LoadWorldFile;
using config::MechanismSpec;
using config::WorldSpec;
using robot::SolveStartGrasp;
using robot::StartGraspSeed;
using robot::StartGraspTarget;

namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr int kManySeeds = 1000;

const WorldSpec& World() {
  static const WorldSpec world = LoadWorldFile(sim::testing::DefaultWorldPath());
  return world;
}
const RandomMechanismRanges& Ranges() {
  static const RandomMechanismRanges ranges = ShippedRandomMechanismRanges();
  return ranges;
}
RandomMechanism Draw(int seed) { return DrawRandomMechanism(static_cast<std::uint64_t>(seed), Ranges(), World()); }

::testing::AssertionResult InRange(double value, const Range& range, double tolerance = 1e-12) {
  if (range.min - tolerance <= value && value <= range.max + tolerance) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << value << " is not in [" << range.min << ", " << range.max << "]";
}
#define EXPECT_IN(...) EXPECT_TRUE(InRange(__VA_ARGS__)) << #__VA_ARGS__

Eigen::Vector3d Horizontal(const Eigen::Vector3d& v) { return Eigen::Vector3d(v.x(), v.y(), 0); }

// The handle's distance from the joint axis.
double LeverArm(const MechanismSpec& s) {
  const Eigen::Vector3d r = s.p_WH - s.p_WA;
  return (r - r.dot(s.axis_W) * s.axis_W).norm();
}

TEST(PortableRandomTest, IsTheStandardEngineWithTheDocumentedMapping) {
  // The standard fixes mt19937_64's output: the 10000th value of a default-seeded engine.
  std::mt19937_64 engine;
  engine.discard(9999);
  EXPECT_EQ(engine(), 9981545732273789042ULL);
  // mt19937_64(42) starts 13930160852258120406, 11788048577503494824, 13874630024467741450; the
  // mapping (x >> 11) * 2^-53 makes them exactly these doubles.
  PortableRandom rng(42);
  EXPECT_EQ(rng.Uniform01(), 0x1.82a3befaddcbcp-1);
  EXPECT_EQ(rng.Uniform01(), 0x1.472f1f73724ap-1);
  EXPECT_EQ(rng.Uniform(2.0, 4.0), 2.0 + 2.0 * 0x1.81192cfe1cbcfp-1);
}

TEST(PortableRandomTest, MapsOntoTheHalfOpenUnitInterval) {
  PortableRandom rng(7);
  double lo = 1, hi = 0;
  for (int i = 0; i < 100000; ++i) {
    const double u = rng.Uniform01();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    ASSERT_EQ(u * 0x1.0p53, std::floor(u * 0x1.0p53));  // a multiple of 2^-53
    lo = std::min(lo, u);
    hi = std::max(hi, u);
  }
  EXPECT_LT(lo, 1e-4);
  EXPECT_GT(hi, 1 - 1e-4);
}

TEST(ParseSeedTest, AcceptsDecimalDigitsUpTo2To64Minus1) {
  EXPECT_EQ(ParseSeed("0"), 0u);
  EXPECT_EQ(ParseSeed("42"), 42u);
  EXPECT_EQ(ParseSeed("007"), 7u);
  EXPECT_EQ(ParseSeed("18446744073709551615"), 18446744073709551615ULL);
  for (const char* bad : {"", "-1", "+1", " 1", "1 ", "1e3", "0x10", "12a", "3.0",
                          "18446744073709551616", "99999999999999999999", "000000000000000000001"})
    EXPECT_FALSE(ParseSeed(bad).has_value()) << "'" << bad << "'";
}

TEST(RandomMechanismTest, TheSameSeedGivesTheSameMechanismBitForBit) {
  for (std::uint64_t seed : {0ULL, 3ULL, 12345678901234567ULL}) {
    const RandomMechanism a = DrawRandomMechanism(seed, Ranges(), World());
    const RandomMechanism b = DrawRandomMechanism(seed, Ranges(), World());
    EXPECT_EQ(a.attempt, b.attempt);
    EXPECT_EQ(a.rejections, b.rejections);
    EXPECT_EQ(a.kind, b.kind);
    EXPECT_EQ(a.variant, b.variant);
    const MechanismSpec &s = a.spec, &t = b.spec;
    EXPECT_EQ(s.name, t.name);
    EXPECT_EQ(s.type, t.type);
    EXPECT_EQ(s.p_WA, t.p_WA);
    EXPECT_EQ(s.axis_W, t.axis_W);
    EXPECT_EQ(s.p_WH, t.p_WH);
    EXPECT_TRUE(s.X_WM.matrix() == t.X_WM.matrix());
    ASSERT_EQ(s.shapes.size(), 1u);
    EXPECT_EQ(s.shapes[0].box_size_m, t.shapes[0].box_size_m);
    ASSERT_TRUE(s.handle_shape && t.handle_shape);
    EXPECT_TRUE(s.handle_shape->X_LS.matrix() == t.handle_shape->X_LS.matrix());
    EXPECT_EQ(s.handle_shape->length_m, t.handle_shape->length_m);
    EXPECT_EQ(s.inertial.mass_kg, t.inertial.mass_kg);
    EXPECT_EQ(s.inertial.I_C_L, t.inertial.I_C_L);
    EXPECT_EQ(s.damping, t.damping);
    EXPECT_EQ(s.friction, t.friction);
    EXPECT_EQ(s.spring_stiffness, t.spring_stiffness);
    EXPECT_EQ(s.spring_preload, t.spring_preload);
    EXPECT_EQ(s.lower, t.lower);
    EXPECT_EQ(s.upper, t.upper);
    EXPECT_EQ(s.target, t.target);
    EXPECT_EQ(s.time_limit_s, t.time_limit_s);
    EXPECT_EQ(s.initial_direction_W, t.initial_direction_W);
    EXPECT_EQ(DescribeMechanism(a), DescribeMechanism(b));
  }
}

TEST(RandomMechanismTest, DifferentSeedsGiveDifferentMechanisms) {
  std::set<std::string> descriptions;
  std::set<std::pair<double, double>> handles;
  for (int seed = 0; seed < 50; ++seed) {
    const RandomMechanism m = Draw(seed);
    descriptions.insert(DescribeMechanism(m));
    handles.insert({m.spec.p_WH.x(), m.spec.p_WH.y()});
  }
  EXPECT_EQ(descriptions.size(), 50u);
  EXPECT_EQ(handles.size(), 50u);
}

void KindsComeInTheProportionsOfTheirWeights(const std::vector<RandomMechanism>& draws) {
  std::map<RandomMechanismKind, int> count;
  std::map<std::string, int> variants;
  for (const RandomMechanism& m : draws) {
    ++count[m.kind];
    ++variants[m.variant];
  }
  const RandomMechanismRanges& r = Ranges();
  const double total = r.weight_side_door + r.weight_flap_door + r.weight_drawer + r.weight_sash + r.weight_crank;
  const std::pair<RandomMechanismKind, double> expected[] = {
      {RandomMechanismKind::kSideDoor, r.weight_side_door}, {RandomMechanismKind::kFlapDoor, r.weight_flap_door},
      {RandomMechanismKind::kDrawer, r.weight_drawer},      {RandomMechanismKind::kSash, r.weight_sash},
      {RandomMechanismKind::kCrank, r.weight_crank}};
  for (const auto& [kind, weight] : expected) {
    ASSERT_GT(weight, 0) << ToString(kind);
    // Binomial standard deviation at n = 1000 is at most 1.6 %; allow 5 %.
    EXPECT_NEAR(count[kind] / static_cast<double>(kManySeeds), weight / total, 0.05) << ToString(kind);
  }
  for (const char* variant : {"hinge left", "hinge right", "hinge below (drop-down)", "hinge above (lift-up flap)"})
    EXPECT_GT(variants[variant], 30) << variant;
}

// Every draw over 1000 seeds lies in the documented ranges, read back from the geometry.
void EveryDrawLiesWithinTheDocumentedRanges(const std::vector<RandomMechanism>& draws) {
  const RandomMechanismRanges& r = Ranges();
  const Eigen::Vector3d p_WB = World().robot.X_WB.translation();
  for (const RandomMechanism& m : draws) {
    SCOPED_TRACE("seed " + std::to_string(m.seed) + ": " + ToString(m.kind) + ", " + m.variant);
    const MechanismSpec& s = m.spec;
    EXPECT_EQ(s.name, "random_" + std::to_string(m.seed));
    EXPECT_GE(m.attempt, 1);
    EXPECT_LE(m.attempt, r.max_attempts);
    EXPECT_EQ(m.rejections.size(), static_cast<std::size_t>(m.attempt - 1));
    // Placement.
    const Eigen::Vector3d d = s.p_WH - p_WB;
    EXPECT_IN(Horizontal(d).norm(), r.handle_distance_m);
    EXPECT_IN(d.z(), r.handle_height_m);
    EXPECT_LE(std::abs(std::atan2(d.y(), d.x())), r.handle_azimuth_max_deg * kDeg + 1e-9);
    ASSERT_TRUE(s.handle_shape.has_value());
    EXPECT_EQ(s.handle_shape->radius_m, r.handle_bar_radius_m);
    EXPECT_EQ(s.shapes.size(), 1u);
    EXPECT_EQ(s.shapes[0].box_size_m, m.body_size_m);
    EXPECT_TRUE(s.X_WM.matrix() == m.X_WM.matrix());
    EXPECT_EQ(s.inertial.mass_kg, m.mass_kg);
    const Eigen::Vector3d x_M = m.X_WM.linear().col(0);  // into the furniture (not for cranks)
    const double behind_handle = (m.X_WM.translation() - s.p_WH).dot(x_M);  // to the box centre
    if (m.kind != RandomMechanismKind::kCrank) {
      EXPECT_IN(s.handle_shape->length_m, r.handle_bar_length_m);
      EXPECT_NEAR(x_M.z(), 0, 1e-12);
      EXPECT_LE(std::acos(std::clamp((-x_M).dot(Horizontal(-d).normalized()), -1.0, 1.0)),
                r.front_yaw_max_deg * kDeg + 1e-9);
      EXPECT_IN(behind_handle - m.body_size_m.x() / 2, r.handle_proud_m);
    }
    // Kind by kind.
    switch (m.kind) {
      case RandomMechanismKind::kSideDoor:
      case RandomMechanismKind::kFlapDoor: {
        const bool side = m.kind == RandomMechanismKind::kSideDoor;
        const DoorRanges& k = side ? r.side_door : r.flap_door;
        EXPECT_EQ(s.type, MechanismSpec::Type::kRevolute);
        EXPECT_NEAR(std::abs(s.axis_W.z()), side ? 1.0 : 0.0, 1e-12);  // vertical or horizontal hinge
        EXPECT_NEAR(LeverArm(s), m.handle_radius_m, 1e-9);
        EXPECT_IN(m.handle_radius_m, k.handle_radius_m);
        const double width = side ? m.body_size_m.y() : m.body_size_m.z();
        const double extent = side ? m.body_size_m.z() : m.body_size_m.y();
        const double proud = behind_handle - m.body_size_m.x() / 2;
        const double along = std::sqrt(m.handle_radius_m * m.handle_radius_m - proud * proud);
        EXPECT_IN(width - along, k.edge_margin_m, 1e-9);
        EXPECT_IN(extent, k.extent_along_hinge_m);
        EXPECT_EQ(m.body_size_m.x(), k.thickness_m);
        EXPECT_IN(m.mass_kg, k.mass_kg);
        EXPECT_IN(s.damping, k.damping_Nms_per_rad);
        EXPECT_IN(s.friction, k.friction_Nm);
        EXPECT_IN(s.spring_stiffness, k.spring_Nm_per_rad);
        EXPECT_IN(s.spring_preload, k.preload_Nm);
        EXPECT_IN(s.target / kDeg, k.target_deg, 1e-9);
        EXPECT_EQ(s.lower, 0);
        EXPECT_NEAR(s.upper - s.target, k.upper_beyond_target_deg * kDeg, 1e-12);
        EXPECT_NEAR(s.time_limit_s, r.time_limit_base_s + r.time_limit_per_m_s * m.handle_radius_m * s.target, 1e-9);
        break;
      }
      case RandomMechanismKind::kDrawer:
      case RandomMechanismKind::kSash: {
        const bool drawer = m.kind == RandomMechanismKind::kDrawer;
        const DrawerRanges& k = drawer ? r.drawer : r.sash;
        EXPECT_EQ(s.type, MechanismSpec::Type::kPrismatic);
        // A drawer comes out of its front towards the robot; a sash goes up.
        EXPECT_EQ(s.axis_W, drawer ? Eigen::Vector3d(-x_M) : Eigen::Vector3d::UnitZ());
        EXPECT_EQ(m.handle_radius_m, 0);
        EXPECT_IN(m.body_size_m.x(), k.depth_m);
        EXPECT_IN(m.body_size_m.y(), k.width_m);
        EXPECT_IN(m.body_size_m.z(), k.height_m);
        EXPECT_IN(m.mass_kg, k.mass_kg);
        EXPECT_IN(s.damping, k.damping_Ns_per_m);
        EXPECT_IN(s.friction, k.friction_N);
        EXPECT_IN(s.spring_stiffness, k.spring_N_per_m);
        EXPECT_IN(s.spring_preload, k.preload_N);
        EXPECT_IN(s.target, k.target_m);
        EXPECT_EQ(s.lower, 0);
        EXPECT_NEAR(s.upper - s.target, k.upper_beyond_target_m, 1e-12);
        EXPECT_NEAR(s.time_limit_s, r.time_limit_base_s + r.time_limit_per_m_s * s.target, 1e-9);
        break;
      }
      case RandomMechanismKind::kCrank: {
        const CrankRanges& k = r.crank;
        EXPECT_EQ(s.type, MechanismSpec::Type::kContinuous);
        EXPECT_TRUE(std::abs(s.axis_W.z()) < 1e-12 || std::abs(std::abs(s.axis_W.z()) - 1) < 1e-12);
        EXPECT_NEAR(LeverArm(s), m.handle_radius_m, 1e-9);
        EXPECT_IN(m.handle_radius_m, k.radius_m);
        EXPECT_NEAR(m.body_size_m.x(), m.handle_radius_m + k.arm_width_m, 1e-12);
        EXPECT_EQ(m.body_size_m.y(), k.arm_width_m);
        EXPECT_EQ(m.body_size_m.z(), k.arm_thickness_m);
        EXPECT_IN(s.handle_shape->length_m, r.handle_proud_m);  // the knob
        EXPECT_IN(m.mass_kg, k.mass_kg);
        EXPECT_IN(s.damping, k.damping_Nms_per_rad);
        EXPECT_IN(s.friction, k.friction_Nm);
        EXPECT_EQ(s.spring_stiffness, 0);
        EXPECT_EQ(s.spring_preload, 0);
        EXPECT_IN(s.target / (2 * M_PI), k.target_turns, 1e-9);
        EXPECT_EQ(s.lower, -std::numeric_limits<double>::infinity());
        EXPECT_EQ(s.upper, std::numeric_limits<double>::infinity());
        break;
      }
    }
  }
}

void FirstGuessIsUniformOnThe30DegreeCapAroundTheTrueTangent(const std::vector<RandomMechanism>& draws) {
  const double max_rad = Ranges().initial_direction_max_error_deg * kDeg;
  ASSERT_EQ(Ranges().initial_direction_max_error_deg, 30);
  double largest = 0;
  int outer_half = 0;  // guesses in the outer half of the cap's solid angle
  const double cos_half = (1 + std::cos(max_rad)) / 2;
  for (const RandomMechanism& m : draws) {
    const MechanismSpec& s = m.spec;
    // The true tangent, as the simulator defines it (bullet_world.h).
    const Eigen::Vector3d tangent = s.type == MechanismSpec::Type::kPrismatic
                                        ? s.axis_W
                                        : Eigen::Vector3d(s.axis_W.cross(s.p_WH - s.p_WA).normalized());
    EXPECT_NEAR((tangent - m.initial_tangent_W).norm(), 0, 1e-12) << m.seed;
    EXPECT_NEAR(s.initial_direction_W.norm(), 1, 1e-12);
    const double angle = std::acos(std::clamp(s.initial_direction_W.dot(tangent), -1.0, 1.0));
    EXPECT_LE(angle, max_rad + 1e-12) << m.seed;
    EXPECT_NEAR(angle / kDeg, m.initial_direction_error_deg, 1e-6);
    largest = std::max(largest, angle);
    if (std::cos(angle) < cos_half) ++outer_half;
  }
  EXPECT_GT(largest, 29 * kDeg);
  // Uniform on the cap: half the draws fall in the outer half of its area (binomial sd 1.6 %).
  EXPECT_NEAR(outer_half / static_cast<double>(kManySeeds), 0.5, 0.06);
}

TEST(RequiredHandleForceTest, HandWorkedCases) {
  const Eigen::Vector3d g(0, 0, -9.81);
  MechanismSpec sash;  // 3 kg lifted: weight + friction + preload + stiffness * upper
  sash.type = MechanismSpec::Type::kPrismatic;
  sash.axis_W = Eigen::Vector3d::UnitZ();
  sash.friction = 2;
  sash.spring_preload = 1;
  sash.spring_stiffness = 10;
  sash.upper = 0.3;
  EXPECT_NEAR(RequiredHandleForce_N(sash, 3.0, Eigen::Vector3d::Zero(), g), 3 * 9.81 + 2 + 1 + 3, 1e-12);
  MechanismSpec drawer = sash;  // the weight is across a horizontal drawer's motion
  drawer.axis_W = -Eigen::Vector3d::UnitX();
  EXPECT_NEAR(RequiredHandleForce_N(drawer, 3.0, Eigen::Vector3d::Zero(), g), 2 + 1 + 3, 1e-12);

  MechanismSpec door;  // vertical hinge: no weight torque; (friction + preload + k upper) / r
  door.type = MechanismSpec::Type::kRevolute;
  door.axis_W = -Eigen::Vector3d::UnitZ();
  door.p_WA = Eigen::Vector3d(0.8, 0.5, 0.5);
  door.p_WH = Eigen::Vector3d(0.75, 0.0, 0.5);  // 0.5 m from the axis, 5 cm proud
  door.friction = 1;
  door.spring_preload = 0.5;
  door.spring_stiffness = 2;
  door.upper = 1.5;
  const double r = std::hypot(0.05, 0.5);
  EXPECT_NEAR(RequiredHandleForce_N(door, 4.0, Eigen::Vector3d(0.81, 0.25, 0.5), g), (1 + 0.5 + 3) / r, 1e-12);
  MechanismSpec flap = door;  // horizontal hinge 0.4 m below the handle, centre of mass 0.2 m up
  flap.axis_W = -Eigen::Vector3d::UnitY();
  flap.p_WA = Eigen::Vector3d(0.8, 0.0, 0.1);
  flap.p_WH = Eigen::Vector3d(0.8, 0.0, 0.5);
  EXPECT_NEAR(RequiredHandleForce_N(flap, 2.0, Eigen::Vector3d(0.8, 0.0, 0.3), g),
              (2.0 * 9.81 * 0.2 + 1 + 0.5 + 3) / 0.4, 1e-12);
  // A crank has no upper limit: the spring counts to the target.
  MechanismSpec crank = flap;
  crank.type = MechanismSpec::Type::kContinuous;
  crank.upper = std::numeric_limits<double>::infinity();
  crank.target = 2.0;
  EXPECT_NEAR(RequiredHandleForce_N(crank, 2.0, Eigen::Vector3d(0.8, 0.0, 0.3), g),
              (2.0 * 9.81 * 0.2 + 1 + 0.5 + 4) / 0.4, 1e-12);
}

TEST(GravityOpeningForceTest, HandWorkedCases) {
  const Eigen::Vector3d g(0, 0, -9.81);
  MechanismSpec sash;
  sash.type = MechanismSpec::Type::kPrismatic;
  sash.axis_W = Eigen::Vector3d::UnitZ();
  EXPECT_NEAR(GravityOpeningForce(sash, 2.0, Eigen::Vector3d::Zero(), g), -2 * 9.81, 1e-12);
  // A drop-down door hinged along -y at the origin (opening tips its top towards -x): a centre of
  // mass 1 cm in front of the axis (-x) at 0.2 m height opens it with m g 0.01.
  MechanismSpec door;
  door.type = MechanismSpec::Type::kRevolute;
  door.axis_W = -Eigen::Vector3d::UnitY();
  EXPECT_NEAR(GravityOpeningForce(door, 3.0, Eigen::Vector3d(-0.01, 0, 0.2), g), 3 * 9.81 * 0.01, 1e-12);
  EXPECT_NEAR(GravityOpeningForce(door, 3.0, Eigen::Vector3d(0.01, 0, 0.2), g), -3 * 9.81 * 0.01, 1e-12);
}

// The bound is an upper bound: the static force needed at every opening, worked out with the body's
// true rotated centre of mass, never exceeds it; and every draw stays under the share of the limit.
void WeightFrictionAndSpringStayWellUnderTheForceLimit(const std::vector<RandomMechanism>& draws) {
  const double limit_N = World().params.force_limit.limit_N;
  ASSERT_EQ(limit_N, 60);
  ASSERT_EQ(Ranges().max_force_share, 0.6);
  double largest = 0;
  for (const RandomMechanism& m : draws) {
    const MechanismSpec& s = m.spec;
    const double bound = RequiredHandleForce_N(s, m.mass_kg, m.X_WM.translation(), World().gravity_W);
    EXPECT_EQ(bound, m.required_force_N);
    EXPECT_LE(bound, 0.6 * limit_N) << m.seed;
    largest = std::max(largest, bound);
    const double travel = std::isfinite(s.upper) ? s.upper : s.target;
    for (int k = 0; k <= 40; ++k) {
      const double q = travel * k / 40;
      double needed = 0;
      const Eigen::Vector3d weight = m.mass_kg * World().gravity_W;
      if (s.type == MechanismSpec::Type::kPrismatic) {
        needed = std::abs(weight.dot(s.axis_W)) + s.friction + s.spring_preload + s.spring_stiffness * q;
      } else {
        const Eigen::Vector3d p_WC = s.p_WA + Eigen::AngleAxisd(q, s.axis_W) * (m.X_WM.translation() - s.p_WA);
        const double gravity_Nm = std::abs(s.axis_W.dot((p_WC - s.p_WA).cross(weight)));
        needed = (gravity_Nm + s.friction + s.spring_preload + s.spring_stiffness * q) / LeverArm(s);
      }
      EXPECT_LE(needed, bound + 1e-9) << m.seed << " at " << q;
    }
  }
  EXPECT_GT(largest, 0.4 * limit_N);  // the ranges do reach towards the bound
}

void EveryDrawRestsWhenClosedAndIsHeldByTheEpisodesStartGrasp(const std::vector<RandomMechanism>& draws) {
  const geometry::KinematicChain chain = geometry::KinematicChain::FromUrdfFile(
      World().robot.urdf_path, World().robot.base_link, World().robot.ee_link);
  for (int seed = 0; seed < 200; ++seed) {  // IK twice a draw: the first 200
    const RandomMechanism& m = draws[seed];
    const MechanismSpec& s = m.spec;
    const double drive =
        GravityOpeningForce(s, m.mass_kg, m.X_WM.translation(), World().gravity_W) - s.spring_preload;
    EXPECT_LE(drive, s.friction) << seed;
    if (s.lower != 0) {
      EXPECT_GE(drive, -s.friction) << seed;
    }
    const Eigen::Vector3d p_target =
        s.type == MechanismSpec::Type::kPrismatic
            ? Eigen::Vector3d(s.p_WH + s.target * s.axis_W)
            : Eigen::Vector3d(s.p_WA + Eigen::AngleAxisd(s.target, s.axis_W) * (s.p_WH - s.p_WA));
    for (const Eigen::Vector3d& p : {s.p_WH, p_target})
      EXPECT_TRUE(SolveStartGrasp(chain, World().robot, p, StartGraspSeed(chain, World().robot, p)))
          << seed << ": handle at " << p.transpose();
  }
}

TEST(RandomMechanismTest, TheWorldKeepsOnlyTheRobot) {
  const WorldSpec kitchen = LoadWorldFile(sim::testing::SourcePath("worlds/kitchen.yaml"));
  ASSERT_FALSE(kitchen.furniture.empty());
  const RandomMechanism m = DrawRandomMechanism(5, Ranges(), kitchen);
  const WorldSpec w = RandomMechanismWorld(kitchen, m);
  EXPECT_TRUE(w.furniture.empty());
  ASSERT_EQ(w.mechanisms.size(), 1u);
  EXPECT_EQ(w.mechanisms[0].name, "random_5");
  EXPECT_EQ(w.robot.urdf_path, kitchen.robot.urdf_path);
  EXPECT_TRUE(w.robot.X_WB.matrix() == kitchen.robot.X_WB.matrix());
  EXPECT_EQ(w.params.force_limit.limit_N, kitchen.params.force_limit.limit_N);
  EXPECT_EQ(w.time_step_s, kitchen.time_step_s);
}

TEST(RandomMechanismTest, PlacementFollowsTheRobotBase) {
  WorldSpec moved = World();
  moved.robot.X_WB.translation() = Eigen::Vector3d(2.0, -1.0, 0.3);
  moved.robot.X_WB.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  for (int seed = 0; seed < 20; ++seed) {
    const RandomMechanism m = DrawRandomMechanism(seed, Ranges(), moved);
    const Eigen::Vector3d p_BH = moved.robot.X_WB.inverse() * m.spec.p_WH;
    EXPECT_IN(Horizontal(p_BH).norm(), Ranges().handle_distance_m);
    EXPECT_IN(p_BH.z(), Ranges().handle_height_m);
    EXPECT_LE(std::abs(std::atan2(p_BH.y(), p_BH.x())), Ranges().handle_azimuth_max_deg * kDeg + 1e-9);
  }
}

// The YAML of --describe, pasted under a robot, reads back as the drawn mechanism.
TEST(RandomMechanismTest, DescribedYamlReadsBackAsTheSameMechanism) {
  std::map<RandomMechanismKind, int> one_of_each;
  std::map<int, RandomMechanism> drawn;
  for (int seed = 0; seed < kManySeeds && one_of_each.size() < 5; ++seed) {
    drawn.emplace(seed, Draw(seed));
    one_of_each.emplace(drawn.at(seed).kind, seed);
  }
  ASSERT_EQ(one_of_each.size(), 5u);
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "ajar_random_mechanism_test.yaml";
  for (const auto& [kind, seed] : one_of_each) {
    const RandomMechanism& m = drawn.at(seed);
    SCOPED_TRACE(std::string(ToString(kind)) + " seed " + std::to_string(seed));
    {
      std::ofstream file(path);
      file << "gravity_m_per_s2: [0, 0, -9.81]\ntime_step_s: 0.001\n"
           << "params: " << sim::testing::SourcePath("worlds/params/default.yaml") << "\n"
           << "robot:\n  model: lwr4\n  base_pose: {xyz_m: [0, 0, 0], rpy_deg: [0, 0, 0]}\n"
           << "  seed_posture_deg: [0, 40, 0, 70, 0, -20, 0]\n"
           << DescribeRanges(Ranges()) << DescribeMechanism(m);
    }
    const WorldSpec read = LoadWorldFile(path.string());
    ASSERT_EQ(read.mechanisms.size(), 1u);
    const MechanismSpec &a = m.spec, &b = read.mechanisms[0];
    EXPECT_EQ(b.name, a.name);
    EXPECT_EQ(b.type, a.type);
    EXPECT_LT((b.axis_W - a.axis_W).norm(), 1e-8);
    if (a.rotates()) {
      EXPECT_LT((b.p_WA - a.p_WA).norm(), 1e-8);
    }
    EXPECT_LT((b.p_WH - a.p_WH).norm(), 1e-8);
    EXPECT_LT((b.X_WM.matrix() - a.X_WM.matrix()).norm(), 1e-7);
    ASSERT_EQ(b.shapes.size(), 1u);
    EXPECT_LT((b.shapes[0].box_size_m - a.shapes[0].box_size_m).norm(), 1e-8);
    EXPECT_NEAR(b.inertial.mass_kg, a.inertial.mass_kg, 1e-8);
    ASSERT_TRUE(b.handle_shape.has_value());
    EXPECT_NEAR(b.handle_shape->radius_m, a.handle_shape->radius_m, 1e-9);
    EXPECT_NEAR(b.handle_shape->length_m, a.handle_shape->length_m, 1e-8);
    EXPECT_LT((b.handle_shape->X_LS.matrix() - a.handle_shape->X_LS.matrix()).norm(), 1e-7);
    EXPECT_NEAR(b.damping, a.damping, 1e-8);
    EXPECT_NEAR(b.friction, a.friction, 1e-8);
    EXPECT_NEAR(b.spring_stiffness, a.spring_stiffness, 1e-8);
    EXPECT_NEAR(b.spring_preload, a.spring_preload, 1e-8);
    EXPECT_EQ(b.lower, a.lower);
    if (std::isfinite(a.upper)) {
      EXPECT_NEAR(b.upper, a.upper, 1e-8);
    } else {
      EXPECT_EQ(b.upper, a.upper);
    }
    EXPECT_NEAR(b.target, a.target, 1e-8);
    EXPECT_NEAR(b.time_limit_s, a.time_limit_s, 1e-7);
    EXPECT_LT((b.initial_direction_W - a.initial_direction_W).norm(), 1e-8);
  }
  std::filesystem::remove(path);
}

TEST(RandomMechanismRangesTest, ARobotThatReachesNothingIsAnInputErrorNamingTheWorld) {
  WorldSpec world = LoadWorldFile(sim::testing::DefaultWorldPath());
  RandomMechanismRanges r = ShippedRandomMechanismRanges();
  r.handle_distance_m = {3.0, 4.0};  // far beyond the LWR's 0.9 m
  r.max_attempts = 5;
  try {
    DrawRandomMechanism(0, r, world);
    FAIL() << "an unreachable draw was accepted";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(world.path), std::string::npos) << what;
    EXPECT_NE(what.find("in 5 draws"), std::string::npos) << what;
    EXPECT_NE(what.find("out of reach"), std::string::npos) << what;
  }
}

TEST(StartGraspTest, SeedTurnsTheFirstJointTowardsTheHandle) {
  const WorldSpec world = LoadWorldFile(sim::testing::DefaultWorldPath());
  const geometry::KinematicChain chain = geometry::KinematicChain::FromUrdfFile(
      world.robot.urdf_path, world.robot.base_link, world.robot.ee_link);
  const controller::VectorJ ahead = StartGraspSeed(chain, world.robot, Eigen::Vector3d(0.6, 0, 0.4));
  EXPECT_NEAR(ahead[0], world.robot.seed_posture_rad[0], 1e-12);
  const controller::VectorJ left = StartGraspSeed(chain, world.robot, Eigen::Vector3d(0.5, 0.5, 0.4));
  EXPECT_NEAR(left[0], world.robot.seed_posture_rad[0] + M_PI / 4, 1e-12);
  for (int i = 1; i < chain.num_joints(); ++i) EXPECT_EQ(left[i], world.robot.seed_posture_rad[i]);
  const geometry::IkTarget target = StartGraspTarget(world.robot, Eigen::Vector3d(0.5, 0.5, 0.4));
  ASSERT_TRUE(target.direction_W.has_value());
  EXPECT_LT((*target.direction_W - Eigen::Vector3d(1, 1, 0).normalized()).norm(), 1e-12);
}

// One test over 1000 seeds (drawing them takes seconds; ctest runs each test in its own process).
TEST(RandomMechanismTest, AThousandSeedsStayInTheirRangesOnTheCapAndUnderTheForceBound) {
  std::vector<RandomMechanism> draws;
  for (int seed = 0; seed < kManySeeds; ++seed) draws.push_back(Draw(seed));
  {
    SCOPED_TRACE("kinds in proportion");
    KindsComeInTheProportionsOfTheirWeights(draws);
  }
  {
    SCOPED_TRACE("documented ranges");
    EveryDrawLiesWithinTheDocumentedRanges(draws);
  }
  {
    SCOPED_TRACE("first guess on the 30 deg cap");
    FirstGuessIsUniformOnThe30DegreeCapAroundTheTrueTangent(draws);
  }
  {
    SCOPED_TRACE("weight + friction + spring bound");
    WeightFrictionAndSpringStayWellUnderTheForceLimit(draws);
  }
  {
    SCOPED_TRACE("at rest and reachable");
    EveryDrawRestsWhenClosedAndIsHeldByTheEpisodesStartGrasp(draws);
  }
}

// A seed names its mechanism for good (a suite's JSON lines and `ajar run --random-mechanism` name
// it by its seed): what the shipped ranges draw from seed 700000 on worlds/default.yaml, the first
// of the README's sweep, is pinned, with the record of the 41 draws the checks turned down (the
// base-clearance, reach and reach-margin checks, each with the opening it failed at). The values
// to 1e-12, not to the bit: the draw's sin and cos are the platform's libm's.
TEST(RandomMechanismTest, ASeedDrawsWhatItDrewBefore) {
  const RandomMechanism m = DrawRandomMechanism(700000, Ranges(), World());
  EXPECT_EQ(m.attempt, 42);
  constexpr double kTolerance = 1e-12;
  EXPECT_TRUE(m.spec.p_WH.isApprox(
      Eigen::Vector3d(0x1.ca28f5ba44c37p-2, -0x1.190449e4400c9p-1, 0x1.9c2eabb6166fdp-3),
      kTolerance))
      << m.spec.p_WH.transpose();
  EXPECT_TRUE(m.spec.p_WA.isApprox(
      Eigen::Vector3d(0x1.dcdc5d1f2c5ccp-2, -0x1.2b460a9358d94p-1, -0x1.b08cc1c2eff1cp-5),
      kTolerance))
      << m.spec.p_WA.transpose();
  EXPECT_NEAR(m.spec.target, 0x1.1d5728ece9498p+0, kTolerance);
  EXPECT_NEAR(m.mass_kg, 0x1.3a38a437ab894p+0, kTolerance);
  const std::string kind = "flap-door, hinge below (drop-down): ";
  std::map<std::string, int> reasons;
  for (const std::string& why : m.rejections) ++reasons[why.substr(0, why.find(" at opening"))];
  EXPECT_EQ(reasons, (std::map<std::string, int>{
                         {kind + "body passes within 0.25 m of the robot base's axis", 22},
                         {kind + "handle out of reach", 18},
                         {kind + "no 0.05 m reach margin", 1}}));
  ASSERT_EQ(m.rejections.size(), 41u);
  EXPECT_EQ(m.rejections.front(),
            kind + "body passes within 0.25 m of the robot base's axis at opening 50 deg");
  EXPECT_EQ(m.rejections.back(), kind + "handle out of reach at opening 26 deg");
}

}  // namespace
}  // namespace ajar::scenario
