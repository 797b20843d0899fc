// The self-collision filter (geometry/self_collision.h): adjacent, default, always and SRDF pairs
// on hand-made chains whose distances are worked out by hand, the shipped LWR, and the test robot
// written the way public descriptions are (tests/data/iiwa_spheres).
#include "ajar/geometry/self_collision.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

namespace ajar::geometry {
namespace {

const std::string kSource = AJAR_SOURCE_DIR;
const std::string kIiwaUrdf = kSource + "/tests/data/iiwa_spheres/urdf/iiwa_spheres.urdf";
const std::string kIiwaSrdf = kSource + "/tests/data/iiwa_spheres/config/iiwa_spheres.srdf";

std::string Write(const std::string& name, const std::string& text) {
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream(path) << text;
  return path;
}

// tests/data/folding_arm.urdf with its base sphere's radius r0 and link 2's sphere at x2 along
// link 2 from joint 2 (the file's: 0.05 and 0.2 m). With x2 = 0.2, folding joint 2 by q brings
// the spheres 0.4 |cos(q / 2)| apart; with x2 = -0.2, 0.4 |sin(q / 2)|.
KinematicChain FoldingChain(double r0, double x2) {
  std::ifstream in(kSource + "/tests/data/folding_arm.urdf");
  std::string urdf((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto replace = [&urdf](const std::string& from, const std::string& to) {
    const auto at = urdf.find(from);
    if (at == std::string::npos) throw std::runtime_error("'" + from + "' is not in the file");
    urdf.replace(at, from.size(), to);
  };
  replace(R"(<geometry><sphere radius="0.05"/>)",
          R"(<geometry><sphere radius=")" + std::to_string(r0) + R"("/>)");
  replace(R"(<collision><origin xyz="0.2 0 0"/>)",
          R"(<collision><origin xyz=")" + std::to_string(x2) + R"( 0 0"/>)");
  return KinematicChain::FromUrdfFile(
      Write("ajar_fold_" + std::to_string(r0) + "_" + std::to_string(x2) + ".urdf", urdf), "l0",
      "ee");
}

VectorJ Q(double q1, double q2) {
  VectorJ q(2);
  q << q1, q2;
  return q;
}

TEST(SelfCollisionFilterTest, APairApartAtRestAndOftenIsCheckedAndItsOverlapMeasured) {
  // r0 = 0.05: the spheres meet when 0.4 |cos(q/2)| <= 0.1, |q| >= 2.636 rad: 15% of the range.
  const KinematicChain chain = FoldingChain(0.05, 0.2);
  const SelfCollisionFilter filter = SelfCollisionFilter::Compute(chain);
  EXPECT_TRUE(filter.filtered().empty());  // link 1 has no shapes: no adjacent pair to list
  ASSERT_EQ(filter.CheckedPairs(chain).size(), 1u);
  EXPECT_TRUE(filter.Checked(0, 2));
  EXPECT_FALSE(DeepestSelfOverlap(chain, filter, Q(0, 2.5)));
  // q = 3: 0.4 cos(1.5) = 0.0282949 m apart, so 0.1 - 0.0282949 deep.
  const auto overlap = DeepestSelfOverlap(chain, filter, Q(0.7, 3.0));
  ASSERT_TRUE(overlap);
  EXPECT_EQ(overlap->link_a, 0);
  EXPECT_EQ(overlap->link_b, 2);
  EXPECT_NEAR(overlap->depth_m, 0.1 - 0.4 * std::cos(1.5), 1e-9);
  EXPECT_EQ(Describe(chain, *overlap), "links 'l0' and 'l2' overlap by 71.7 mm");
}

TEST(SelfCollisionFilterTest, APairThatOverlapsInNearlyEveryPostureIsAlways) {
  // r0 = 0.3499: apart only while 0.4 |cos(q/2)| > 0.3999, |q| < 0.045 rad, 1.4% of the range
  // (the zero configuration among it, so not default).
  const KinematicChain chain = FoldingChain(0.3499, 0.2);
  const SelfCollisionFilter filter = SelfCollisionFilter::Compute(chain);
  ASSERT_EQ(filter.filtered().size(), 1u);
  EXPECT_EQ(filter.filtered()[0].reason, SelfPairReason::kAlways);
  EXPECT_FALSE(filter.Checked(0, 2));
  EXPECT_FALSE(DeepestSelfOverlap(chain, filter, Q(0, 3.0)));  // filtered: never reported
}

TEST(SelfCollisionFilterTest, APairOverlappingAtRestIsDefaultOnlyIfItOverlapsInEveryPosture) {
  // x2 = -0.2: at zero the spheres coincide; they part at 0.4 |sin(q/2)| > 0.1, |q| > 0.505 rad:
  // together in 16% of the range, not always.
  const KinematicChain chain = FoldingChain(0.05, -0.2);
  const SelfCollisionFilter at_rest = SelfCollisionFilter::Compute(chain);
  ASSERT_EQ(at_rest.filtered().size(), 1u);
  EXPECT_EQ(at_rest.filtered()[0].reason, SelfPairReason::kDefault);
  // A posture of the robot's own (its home, say) where they are apart: checked.
  const SelfCollisionFilter with_home = SelfCollisionFilter::Compute(chain, {}, {Q(0, 1.0)});
  EXPECT_TRUE(with_home.Checked(0, 2));
}

TEST(SelfCollisionFilterTest, TheLwrFiltersItsAdjacentPairsOnly) {
  const KinematicChain chain = KinematicChain::FromUrdfFile(
      kSource + "/worlds/robots/lwr4.urdf", "lwr_base", "lwr_ee");
  const SelfCollisionFilter filter = SelfCollisionFilter::Compute(chain);
  ASSERT_EQ(filter.filtered().size(), 7u);
  for (const FilteredPair& pair : filter.filtered()) {
    EXPECT_EQ(pair.reason, SelfPairReason::kAdjacent);
    EXPECT_EQ(pair.link_b, pair.link_a + 1);
  }
  EXPECT_EQ(filter.CheckedPairs(chain).size(), 21u);
}

TEST(SelfCollisionFilterTest, TheTestRobotsWristPairIsFilteredByItsSrdfAlone) {
  const KinematicChain chain =
      KinematicChain::FromUrdfFile(kIiwaUrdf, "iiwa_link_0", "iiwa_link_ee");
  const int link5 = chain.FindFrame("iiwa_link_5")->first;
  const int link7 = chain.FindFrame("iiwa_link_7")->first;
  const std::vector<VectorJ> postures{
      (VectorJ(7) << 0, 40, 0, -70, 0, 40, 0).finished() * M_PI / 180,
      (VectorJ(7) << 0, -30, 0, -90, 0, 30, 0).finished() * M_PI / 180};
  const SelfCollisionFilter without = SelfCollisionFilter::Compute(chain, {}, postures);
  EXPECT_TRUE(without.Checked(link5, link7));
  const auto srdf = ReadSrdfDisabledCollisions(kIiwaSrdf, UrdfLinkNames(kIiwaUrdf));
  ASSERT_EQ(srdf.size(), 2u);
  EXPECT_EQ(srdf[1].link1, "iiwa_link_5");
  EXPECT_EQ(srdf[1].reason, "User");
  const SelfCollisionFilter with = SelfCollisionFilter::Compute(chain, srdf, postures);
  EXPECT_FALSE(with.Checked(link5, link7));
  bool found = false;
  for (const FilteredPair& pair : with.filtered()) {
    if (pair.link_a != link5 || pair.link_b != link7) continue;
    found = true;
    EXPECT_EQ(pair.reason, SelfPairReason::kSrdf);
    EXPECT_EQ(pair.detail, "User, line " + std::to_string(srdf[1].line));
  }
  EXPECT_TRUE(found);
  // At rest (zero) the two overlap: without the SRDF that is a start the checks refuse.
  const auto overlap = DeepestSelfOverlap(chain, without, VectorJ::Zero(7));
  ASSERT_TRUE(overlap);
  EXPECT_EQ(overlap->link_a, link5);
  EXPECT_EQ(overlap->link_b, link7);
  EXPECT_FALSE(DeepestSelfOverlap(chain, with, VectorJ::Zero(7)));
}

TEST(SrdfTest, AnUnknownLinkIsAnErrorNamingTheFileTheLineAndTheLink) {
  const std::string path = Write("ajar_bad.srdf", R"(<?xml version="1.0"?>
<robot name="x">
  <disable_collisions link1="iiwa_link_1" link2="iiwa_link_3" reason="Never"/>
  <disable_collisions link1="iiwa_link_5" link2="iiwa_link_9" reason="User"/>
</robot>
)");
  try {
    ReadSrdfDisabledCollisions(path, UrdfLinkNames(kIiwaUrdf));
    ADD_FAILURE() << "expected a ModelError";
  } catch (const ModelError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path + ":4"), std::string::npos) << what;
    EXPECT_NE(what.find("link2='iiwa_link_9'"), std::string::npos) << what;
  }
}

TEST(SrdfTest, AMissingOrMalformedFileIsAnErrorNamingIt) {
  EXPECT_THROW(ReadSrdfDisabledCollisions("/nonexistent/robot.srdf", {}), ModelError);
  const std::string path = Write("ajar_malformed.srdf", "<robot>\n  <disable_collisions link1=\"a\"\n");
  try {
    ReadSrdfDisabledCollisions(path, {"a"});
    ADD_FAILURE() << "expected a ModelError";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ajar::geometry
