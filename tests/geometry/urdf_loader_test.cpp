// Reading chains from URDF: fixed-joint merging worked out by hand, every rejection with a message
// that names the file and the culprit, and the properties the LWR model file must have.
#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "ajar/geometry/kinematic_chain.h"

namespace ajar::geometry {
namespace {

const std::string kLwrPath = std::string(AJAR_SOURCE_DIR) + "/worlds/robots/lwr4.urdf";

// world -(fixed)- base -(j1)- l1 -(fixed)- l1_ext -(j2)- l2 -(fixed)- tool, and a side branch
// base -(fixed)- mount. The chain from base to tool has two movable joints; the fixed parts
// fold into their parents. Only l1_ext's inertial is rotated (rpy) to check the re-expression.
constexpr char kMergeUrdf[] = R"(<robot name="merge">
  <link name="world">
    <inertial><mass value="100"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
  </link>
  <joint name="world_joint" type="fixed"><parent link="world"/><child link="base"/></joint>
  <link name="base">
    <inertial><origin xyz="0 0 0.1"/><mass value="2"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
    <collision><geometry><box size="0.2 0.2 0.1"/></geometry></collision>
  </link>
  <joint name="mount_joint" type="fixed">
    <parent link="base"/><child link="mount"/><origin xyz="0.2 0 0"/>
  </joint>
  <link name="mount">
    <inertial><mass value="1"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
    <collision><geometry><sphere radius="0.05"/></geometry></collision>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="l1"/><origin xyz="0 0 0.5"/><axis xyz="0 0 3"/>
    <limit lower="-1" upper="2" effort="50" velocity="1.5"/>
  </joint>
  <link name="l1">
    <inertial><origin xyz="0 0 0.1"/><mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.02"/></inertial>
    <collision><origin xyz="0 0 0.2"/><geometry><cylinder radius="0.05" length="0.4"/></geometry></collision>
  </link>
  <joint name="l1_ext_joint" type="fixed">
    <parent link="l1"/><child link="l1_ext"/><origin xyz="0 0 0.4" rpy="0 0 1.5707963267948966"/>
  </joint>
  <link name="l1_ext">
    <inertial><origin xyz="0 0 0.1" rpy="1.5707963267948966 0 0"/><mass value="3"/>
      <inertia ixx="0.03" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.01"/></inertial>
    <collision><origin xyz="0 0 0.05"/><geometry><box size="0.1 0.2 0.3"/></geometry></collision>
  </link>
  <joint name="j2" type="revolute">
    <parent link="l1_ext"/><child link="l2"/><origin xyz="0 0 0.2"/><axis xyz="0 1 0"/>
    <limit lower="-0.5" upper="0.5" effort="20" velocity="2"/>
  </joint>
  <link name="l2">
    <inertial><origin xyz="0.1 0 0"/><mass value="0.5"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
  </link>
  <joint name="tool_joint" type="fixed">
    <parent link="l2"/><child link="tool"/><origin xyz="0.3 0 0"/>
  </joint>
  <link name="tool">
    <inertial><mass value="0.25"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
    <collision><geometry><sphere radius="0.02"/></geometry></collision>
  </link>
</robot>)";

// gmock's HasSubstr without the gmock dependency.
::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << text << "' does not contain '" << part << "'";
}

double TotalMass(const KinematicChain& chain) {
  double mass_kg = 0;
  for (const ChainLink& link : chain.links()) mass_kg += link.inertial.mass_kg;
  return mass_kg;
}

TEST(UrdfLoaderTest, FixedJointsMergeIntoTheirParents) {
  const KinematicChain chain =
      KinematicChain::FromUrdfString(kMergeUrdf, "base", "tool", "merge.urdf");
  ASSERT_EQ(chain.num_joints(), 2);
  ASSERT_EQ(chain.links().size(), 3u);
  EXPECT_EQ(chain.links()[0].name, "base");
  EXPECT_EQ(chain.links()[1].name, "l1");
  EXPECT_EQ(chain.links()[2].name, "l2");
  EXPECT_EQ(chain.joints()[0].name, "j1");
  EXPECT_EQ(chain.joints()[1].name, "j2");
  // Everything from base down is kept (2 + 1 + 1 + 3 + 0.5 + 0.25); the world above it is not.
  EXPECT_DOUBLE_EQ(TotalMass(chain), 7.75);

  // Base with its mount: 3 kg at (2 (0, 0, 0.1) + 1 (0.2, 0, 0)) / 3; two collision shapes.
  const ChainLink& base = chain.links()[0];
  EXPECT_DOUBLE_EQ(base.inertial.mass_kg, 3);
  EXPECT_TRUE(base.inertial.p_LC.isApprox(Eigen::Vector3d(0.2 / 3, 0, 0.2 / 3), 1e-12));
  ASSERT_EQ(base.collisions.size(), 2u);
  EXPECT_EQ(base.collisions[1].kind, CollisionShape::Kind::kSphere);
  EXPECT_TRUE(base.collisions[1].X_LS.translation().isApprox(Eigen::Vector3d(0.2, 0, 0)));

  // l1 with l1_ext: 4 kg. l1's COM at z = 0.1, l1_ext's at z = 0.4 + 0.1 = 0.5, so the combined
  // COM is at (1 * 0.1 + 3 * 0.5) / 4 = 0.4.
  // l1_ext's inertia diag(0.03, 0.02, 0.01) in its inertial frame: Rx(90 deg) makes it
  // diag(0.03, 0.01, 0.02) in l1_ext's axes, Rz(90 deg) diag(0.01, 0.03, 0.02) in l1's.
  // Parallel axis about z = 0.4: l1 adds 1 * 0.3^2 = 0.09, l1_ext 3 * 0.1^2 = 0.03 to xx and yy.
  // I = diag(0.01 + 0.09 + 0.01 + 0.03, 0.01 + 0.09 + 0.03 + 0.03, 0.02 + 0.02).
  const Inertial& l1 = chain.links()[1].inertial;
  EXPECT_DOUBLE_EQ(l1.mass_kg, 4);
  EXPECT_TRUE(l1.p_LC.isApprox(Eigen::Vector3d(0, 0, 0.4), 1e-12)) << l1.p_LC.transpose();
  const Eigen::Matrix3d expected_I = Eigen::Vector3d(0.14, 0.16, 0.04).asDiagonal();
  EXPECT_NEAR((l1.I_C_L - expected_I).norm(), 0, 1e-12) << l1.I_C_L;
  ASSERT_EQ(chain.links()[1].collisions.size(), 2u);
  const CollisionShape& ext_box = chain.links()[1].collisions[1];
  EXPECT_EQ(ext_box.kind, CollisionShape::Kind::kBox);
  EXPECT_TRUE(ext_box.box_size_m.isApprox(Eigen::Vector3d(0.1, 0.2, 0.3)));
  EXPECT_TRUE(ext_box.X_LS.translation().isApprox(Eigen::Vector3d(0, 0, 0.45), 1e-12));
  EXPECT_TRUE(ext_box.X_LS.linear().isApprox(
      Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix(), 1e-12));
  const CollisionShape& l1_cylinder = chain.links()[1].collisions[0];
  EXPECT_EQ(l1_cylinder.kind, CollisionShape::Kind::kCylinder);
  EXPECT_DOUBLE_EQ(l1_cylinder.radius_m, 0.05);
  EXPECT_DOUBLE_EQ(l1_cylinder.length_m, 0.4);

  // j2's frame folds in the fixed joint: l1 -> l1_ext is (0, 0, 0.4) turned 90 deg about z, then
  // (0, 0, 0.2) along the unchanged z.
  const ChainJoint& j2 = chain.joints()[1];
  EXPECT_TRUE(j2.X_PJ.translation().isApprox(Eigen::Vector3d(0, 0, 0.6), 1e-12));
  EXPECT_TRUE(j2.X_PJ.linear().isApprox(
      Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix(), 1e-12));
  EXPECT_TRUE(j2.axis_J.isApprox(Eigen::Vector3d::UnitY()));
  EXPECT_DOUBLE_EQ(j2.lower, -0.5);
  EXPECT_DOUBLE_EQ(j2.upper, 0.5);
  EXPECT_DOUBLE_EQ(j2.effort_limit, 20);
  EXPECT_DOUBLE_EQ(j2.velocity_limit, 2);
  EXPECT_TRUE(chain.joints()[0].axis_J.isApprox(Eigen::Vector3d::UnitZ()));  // "0 0 3" normalised

  // l2 with the tool (after the last movable joint): 0.75 kg at (0.5 * 0.1 + 0.25 * 0.3) / 0.75 =
  // 1/6 along x; two point masses 0.5 and 0.25 at -1/15 and 2/15 from it give
  // I_yy = I_zz = 0.5 / 225 + 0.25 * 4 / 225 = 1/150.
  const Inertial& l2 = chain.links()[2].inertial;
  EXPECT_DOUBLE_EQ(l2.mass_kg, 0.75);
  EXPECT_TRUE(l2.p_LC.isApprox(Eigen::Vector3d(1.0 / 6, 0, 0), 1e-12));
  EXPECT_NEAR(l2.I_C_L(0, 0), 0, 1e-15);
  EXPECT_NEAR(l2.I_C_L(1, 1), 1.0 / 150, 1e-12);
  EXPECT_NEAR(l2.I_C_L(2, 2), 1.0 / 150, 1e-12);
  ASSERT_EQ(chain.links()[2].collisions.size(), 1u);
  EXPECT_TRUE(chain.links()[2].collisions[0].X_LS.translation().isApprox(Eigen::Vector3d(0.3, 0, 0)));
  // The tip frame is the tool's: X_LE = translation (0.3, 0, 0).
  EXPECT_TRUE(chain.X_LE().translation().isApprox(Eigen::Vector3d(0.3, 0, 0), 1e-12));
  EXPECT_TRUE(chain.X_LE().linear().isApprox(Eigen::Matrix3d::Identity()));
}

TEST(UrdfLoaderTest, TipInsideALinkKeepsTheFixedFramesBeyondIt) {
  // With l2 as the tip, the tool is a fixed side branch: its mass still belongs to l2.
  const KinematicChain chain =
      KinematicChain::FromUrdfString(kMergeUrdf, "base", "l2", "merge.urdf");
  EXPECT_DOUBLE_EQ(TotalMass(chain), 7.75);
  EXPECT_TRUE(chain.X_LE().isApprox(Eigen::Isometry3d::Identity()));
}

// Replaces the first occurrence of `from` in `text`.
std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// Expects FromUrdfString to throw ModelError with all of `parts` in its message.
void ExpectModelError(const std::string& urdf, const std::string& base, const std::string& tip,
                      std::initializer_list<std::string> parts) {
  try {
    KinematicChain::FromUrdfString(urdf, base, tip, "broken.urdf");
    ADD_FAILURE() << "no ModelError";
  } catch (const ModelError& e) {
    const std::string message = e.what();
    EXPECT_TRUE(Contains(message, "broken.urdf: "));
    for (const std::string& part : parts) EXPECT_TRUE(Contains(message, part));
  }
}

TEST(UrdfLoaderTest, RejectsMeshCollisionNamingTheLink) {
  const std::string urdf = Replace(kMergeUrdf, R"(<geometry><cylinder radius="0.05" length="0.4"/>)",
                                   R"(<geometry><mesh filename="l1.stl"/>)");
  ExpectModelError(urdf, "base", "tool", {"link 'l1'", "box, cylinder or sphere"});
}

TEST(UrdfLoaderTest, RejectsRevoluteJointWithoutLimit) {
  const std::string urdf =
      Replace(kMergeUrdf, R"(<limit lower="-0.5" upper="0.5" effort="20" velocity="2"/>)", "");
  ExpectModelError(urdf, "base", "tool", {"j2", "limits"});
}

TEST(UrdfLoaderTest, RejectsEmptyOrInvertedLimits) {
  const std::string urdf =
      Replace(kMergeUrdf, R"(lower="-0.5" upper="0.5")", R"(lower="0.5" upper="-0.5")");
  ExpectModelError(urdf, "base", "tool", {"joint 'j2'", "lower < upper"});
}

TEST(UrdfLoaderTest, RejectsUnknownLinks) {
  ExpectModelError(kMergeUrdf, "base", "nope", {"tip link 'nope'", "not in the model"});
  ExpectModelError(kMergeUrdf, "nope", "tool", {"base link 'nope'", "not in the model"});
}

TEST(UrdfLoaderTest, RejectsTipNotBelowBase) {
  ExpectModelError(kMergeUrdf, "l2", "l1", {"tip link 'l1' is not below base link 'l2'"});
  // A side branch is not below the other branch either.
  ExpectModelError(kMergeUrdf, "mount", "tool", {"tip link 'tool'", "base link 'mount'"});
}

TEST(UrdfLoaderTest, RejectsChainWithoutMovableJoint) {
  ExpectModelError(kMergeUrdf, "base", "mount", {"no movable joint"});
}

TEST(UrdfLoaderTest, RejectsContinuousAndFloatingJoints) {
  const std::string continuous = Replace(kMergeUrdf, R"(name="j2" type="revolute")",
                                         R"(name="j2" type="continuous")");
  ExpectModelError(continuous, "base", "tool", {"joint 'j2'", "continuous"});
  const std::string floating =
      Replace(kMergeUrdf, R"(name="j1" type="revolute")", R"(name="j1" type="floating")");
  ExpectModelError(floating, "base", "tool", {"joint 'j1'", "floating"});
  const std::string planar =
      Replace(kMergeUrdf, R"(name="j1" type="revolute")", R"(name="j1" type="planar")");
  ExpectModelError(planar, "base", "tool", {"joint 'j1'", "planar"});
}

// A straight chain of `n` revolute joints j1..jn between links l0..ln.
std::string StraightChain(int n) {
  std::ostringstream urdf;
  urdf << "<robot name=\"chain\"><link name=\"l0\"/>";
  for (int i = 1; i <= n; ++i) {
    urdf << "<joint name=\"j" << i << "\" type=\"revolute\"><parent link=\"l" << i - 1
         << "\"/><child link=\"l" << i << "\"/><origin xyz=\"0 0 0.1\"/><axis xyz=\"0 1 0\"/>"
         << "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>"
         << "<link name=\"l" << i << "\"/>";
  }
  urdf << "</robot>";
  return urdf.str();
}

TEST(UrdfLoaderTest, AcceptsSevenJointsAndRejectsEight) {
  EXPECT_EQ(KinematicChain::FromUrdfString(StraightChain(7), "l0", "l7", "seven.urdf").num_joints(),
            7);
  ExpectModelError(StraightChain(8), "l0", "l8", {"joint 'j8'", "more than 7 movable joints"});
}

TEST(UrdfLoaderTest, RejectsTextThatIsNotUrdf) {
  ExpectModelError("<robot name=\"x\"><link", "a", "b", {"not a valid URDF"});
}

TEST(UrdfLoaderTest, RejectsMissingFileNamingIt) {
  try {
    KinematicChain::FromUrdfFile("/nonexistent/arm.urdf", "a", "b");
    ADD_FAILURE() << "no ModelError";
  } catch (const ModelError& e) {
    EXPECT_TRUE(Contains(std::string(e.what()), "/nonexistent/arm.urdf: cannot open"));
  }
}

TEST(UrdfLoaderTest, ErrorsFromAFileNameThePath) {
  try {
    KinematicChain::FromUrdfFile(kLwrPath, "lwr_base", "lwr_gripper");
    ADD_FAILURE() << "no ModelError";
  } catch (const ModelError& e) {
    EXPECT_TRUE(Contains(std::string(e.what()), kLwrPath + ": tip link 'lwr_gripper'"));
  }
}

// --- the LWR model file ---------------------------------------------------------------------

// Whether p lies inside one of the link's collision shapes (boxes, cylinders, spheres).
bool InsideSomeShape(const ChainLink& link, const Eigen::Vector3d& p_L) {
  for (const CollisionShape& shape : link.collisions) {
    const Eigen::Vector3d p_S = shape.X_LS.inverse() * p_L;
    switch (shape.kind) {
      case CollisionShape::Kind::kSphere:
        if (p_S.norm() <= shape.radius_m) return true;
        break;
      case CollisionShape::Kind::kCylinder:
        if (p_S.head<2>().norm() <= shape.radius_m && std::abs(p_S.z()) <= shape.length_m / 2) {
          return true;
        }
        break;
      case CollisionShape::Kind::kBox:
        if ((p_S.cwiseAbs().array() <= shape.box_size_m.array() / 2).all()) return true;
        break;
    }
  }
  return false;
}

std::string ReadFile(const std::string& path) {
  std::ifstream file(path);
  EXPECT_TRUE(file) << path;
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

// The <mass value> of link `name`, read straight from the URDF text (not through the loader).
double MassInText(const std::string& urdf, const std::string& name) {
  const std::size_t link = urdf.find("<link name=\"" + name + "\">");
  EXPECT_NE(link, std::string::npos) << name;
  const std::size_t end = urdf.find("</link>", link);
  const std::string tag = "<mass value=\"";
  const std::size_t mass = urdf.find(tag, link);
  if (link == std::string::npos || mass == std::string::npos || mass > end) return 0;
  return std::stod(urdf.substr(mass + tag.size()));
}

TEST(UrdfLwrModelTest, HasTheExpectedStructureAndMass) {
  const KinematicChain chain = KinematicChain::FromUrdfFile(kLwrPath, "lwr_base", "lwr_ee");
  ASSERT_EQ(chain.num_joints(), 7);
  ASSERT_EQ(chain.links().size(), 8u);
  EXPECT_EQ(chain.links()[0].name, "lwr_base");
  const std::string urdf = ReadFile(kLwrPath);
  double total_in_text = MassInText(urdf, "lwr_base") + MassInText(urdf, "lwr_ee");
  for (int i = 1; i <= 7; ++i) {
    const std::string link = "lwr_link" + std::to_string(i);
    EXPECT_EQ(chain.joints()[static_cast<std::size_t>(i - 1)].name, "lwr_j" + std::to_string(i));
    EXPECT_EQ(chain.links()[static_cast<std::size_t>(i)].name, link);
    total_in_text += MassInText(urdf, link);
    if (i < 7) {
      EXPECT_DOUBLE_EQ(chain.links()[static_cast<std::size_t>(i)].inertial.mass_kg,
                       MassInText(urdf, link));
    }
  }
  // Merging the fixed grasp-point link keeps every kilogram: lwr_ee's mass goes into link 7.
  EXPECT_NEAR(TotalMass(chain), total_in_text, 1e-12);
  EXPECT_NEAR(chain.links()[7].inertial.mass_kg,
              MassInText(urdf, "lwr_link7") + MassInText(urdf, "lwr_ee"), 1e-12);
  // An LWR 4 weighs about 16 kg; with a base and tool, between 14 and 20.
  EXPECT_GT(TotalMass(chain), 14);
  EXPECT_LT(TotalMass(chain), 20);
  // The grasp point: 0.078 m flange plus 0.05 m hook along link 7's z.
  EXPECT_TRUE(chain.X_LE().translation().isApprox(Eigen::Vector3d(0, 0, 0.128), 1e-12));
  // Link 7 carries its own cylinder and the grasp point's sphere.
  EXPECT_EQ(chain.links()[7].collisions.size(), 2u);
}

TEST(UrdfLwrModelTest, EveryLinkHasPhysicalMassPropertiesAndShapes) {
  const KinematicChain chain = KinematicChain::FromUrdfFile(kLwrPath, "lwr_base", "lwr_ee");
  for (const ChainLink& link : chain.links()) {
    SCOPED_TRACE(link.name);
    EXPECT_GT(link.inertial.mass_kg, 0.1);
    EXPECT_FALSE(link.collisions.empty());
    for (const CollisionShape& shape : link.collisions) {
      EXPECT_NE(shape.kind, CollisionShape::Kind::kBox);  // cylinders and spheres only
      EXPECT_GE(shape.radius_m, 0.02);
      EXPECT_LE(shape.radius_m, 0.07);
    }
    // Positive principal moments obeying the triangle inequality: a body that could exist.
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(link.inertial.I_C_L);
    const Eigen::Vector3d moments = eigen.eigenvalues();
    EXPECT_GT(moments.minCoeff(), 0);
    EXPECT_LE(moments(2), moments(0) + moments(1) + 1e-15);
    EXPECT_TRUE(InsideSomeShape(link, link.inertial.p_LC)) << link.inertial.p_LC.transpose();
  }
}

TEST(UrdfLwrModelTest, InertialsAreDiagonalWithoutRotationForBullet) {
  // Bullet's URDF importer mishandles rotated inertial frames and off-diagonal inertias, so the
  // file must have neither. Checked on the text, where the loader cannot hide it.
  const std::string urdf = ReadFile(kLwrPath);
  int inertials = 0;
  for (std::size_t at = urdf.find("<inertial>\n"); at != std::string::npos;
       at = urdf.find("<inertial>\n", at + 1)) {
    ++inertials;
    const std::string block = urdf.substr(at, urdf.find("</inertial>", at) - at);
    EXPECT_TRUE(Contains(block, "rpy=\"0 0 0\"")) << block;
    EXPECT_TRUE(Contains(block, "ixy=\"0\" ixz=\"0\"")) << block;
    EXPECT_TRUE(Contains(block, "iyz=\"0\"")) << block;
  }
  EXPECT_EQ(inertials, 9);  // base, seven links, the grasp point
  EXPECT_EQ(urdf.find("<mesh"), std::string::npos);
}

}  // namespace
}  // namespace ajar::geometry
