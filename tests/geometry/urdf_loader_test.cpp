// Reading chains from URDF: fixed-joint merging worked out by hand, every rejection with a message
// that names the file and the culprit, and the properties the LWR and Panda model files must have.
#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "ajar/geometry/kinematic_chain.h"
#include "test_text.h"

namespace ajar::geometry {
namespace {

using test_support::Contains;
using test_support::ReplaceFirst;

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

// --- frames and payloads ----------------------------------------------------------------------

// base -(j1)- arm; on arm, fixed: a sensor (0.4 m up, turned 90 deg about y, massless) carrying a
// hand (1 kg, COM 0.1 m out along the sensor's z) carrying a pad (0.5 kg point mass at (0.1, 0, 0.2)
// in the hand); a finger on a revolute joint off the hand (outside the chain); the tip 0.6 m up.
constexpr char kPayloadUrdf[] = R"(<robot name="payload">
  <link name="base"/>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
  </joint>
  <link name="arm">
    <inertial><origin xyz="0 0 0.2"/><mass value="2"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="sensor_joint" type="fixed">
    <parent link="arm"/><child link="sensor"/><origin xyz="0 0 0.4" rpy="0 1.5707963267948966 0"/>
  </joint>
  <link name="sensor"/>
  <joint name="hand_joint" type="fixed">
    <parent link="sensor"/><child link="hand"/><origin xyz="0 0 0.05"/>
  </joint>
  <link name="hand">
    <inertial><origin xyz="0 0 0.1"/><mass value="1"/>
      <inertia ixx="0.004" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.002"/></inertial>
  </link>
  <joint name="pad_joint" type="fixed">
    <parent link="hand"/><child link="pad"/><origin xyz="0.1 0 0.2"/>
  </joint>
  <link name="pad">
    <inertial><mass value="0.5"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
  </link>
  <joint name="finger_joint" type="revolute">
    <parent link="hand"/><child link="finger"/><axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
  </joint>
  <link name="finger">
    <inertial><mass value="0.3"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
  </link>
  <joint name="tip_joint" type="fixed">
    <parent link="arm"/><child link="tip"/><origin xyz="0 0 0.6"/>
  </joint>
  <link name="tip"/>
</robot>)";

// The hand (1 kg at (0, 0, 0.1) in its frame, diag(0.004, 0.005, 0.002)) with the pad (0.5 kg at
// (0.1, 0, 0.2)): 1.5 kg at (0.1/3, 0, 0.4/3) in the hand frame. Parallel axis for two masses a
// distance r = (0.1, 0, 0.1) apart: the reduced mass 1 * 0.5 / 1.5 = 1/3 times (|r|^2 1 - r r^T)
// adds 0.01/3 to xx and zz, 0.02/3 to yy, and -0.01/3 to xz.
void ExpectHandAndPad(const Inertial& inertial_S, const Eigen::Vector3d& p_S_hand) {
  EXPECT_DOUBLE_EQ(inertial_S.mass_kg, 1.5);
  const Eigen::Vector3d p_SC = p_S_hand + Eigen::Vector3d(0.1 / 3, 0, 0.4 / 3);
  EXPECT_LT((inertial_S.p_LC - p_SC).norm(), 1e-15) << inertial_S.p_LC.transpose();
  Eigen::Matrix3d I;
  I << 0.004 + 0.01 / 3, 0, -0.01 / 3,  //
      0, 0.005 + 0.02 / 3, 0,           //
      -0.01 / 3, 0, 0.002 + 0.01 / 3;
  EXPECT_LT((inertial_S.I_C_L - I).norm(), 1e-15) << inertial_S.I_C_L;
}

TEST(UrdfLoaderTest, RemembersEveryMergedLinkWithItsParentAndOwnInertial) {
  const KinematicChain chain = KinematicChain::FromUrdfString(kPayloadUrdf, "base", "tip", "p.urdf");
  const std::vector<MergedLink>& merged = chain.merged_links();
  // Depth first from each chain link: arm's side branch (sensor, hand, pad) before the path's tip.
  const std::vector<std::string> names{"base", "arm", "sensor", "hand", "pad", "tip"};
  const std::vector<int> links{0, 1, 1, 1, 1, 1};
  const std::vector<int> parents{-1, -1, 1, 2, 3, 1};
  ASSERT_EQ(merged.size(), names.size());
  for (std::size_t i = 0; i < names.size(); ++i) {
    SCOPED_TRACE(names[i]);
    EXPECT_EQ(merged[i].name, names[i]);
    EXPECT_EQ(merged[i].link_index, links[i]);
    EXPECT_EQ(merged[i].parent, parents[i]);
  }
  // Own inertials stay in their own frames.
  EXPECT_DOUBLE_EQ(merged[3].inertial_F.mass_kg, 1);
  EXPECT_TRUE(merged[3].inertial_F.p_LC.isApprox(Eigen::Vector3d(0, 0, 0.1)));
  EXPECT_DOUBLE_EQ(merged[2].inertial_F.mass_kg, 0);
  // The finger is on a movable joint: not part of the chain, nor of the arm's mass (2 + 1 + 0.5).
  EXPECT_DOUBLE_EQ(chain.links()[1].inertial.mass_kg, 3.5);
}

TEST(UrdfLoaderTest, FindsTheFramesOfMergedLinks) {
  const KinematicChain chain = KinematicChain::FromUrdfString(kPayloadUrdf, "base", "tip", "p.urdf");
  const auto hand = chain.FindFrame("hand");
  ASSERT_TRUE(hand);
  EXPECT_EQ(hand->first, 1);
  // Ry(90 deg) takes the sensor's z onto the arm's x: the hand sits 0.05 m along it.
  EXPECT_LT((hand->second.translation() - Eigen::Vector3d(0.05, 0, 0.4)).norm(), 1e-15);
  EXPECT_TRUE(hand->second.linear().isApprox(
      Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix(), 1e-15));
  const auto base = chain.FindFrame("base");
  ASSERT_TRUE(base);
  EXPECT_EQ(base->first, 0);
  EXPECT_TRUE(base->second.isApprox(Eigen::Isometry3d::Identity()));
  EXPECT_FALSE(chain.FindFrame("finger"));
  EXPECT_FALSE(chain.FindFrame("nope"));
}

TEST(UrdfLoaderTest, PayloadBeyondASensorIsTheFixedSubtreeInTheSensorFrame) {
  const KinematicChain chain = KinematicChain::FromUrdfString(kPayloadUrdf, "base", "tip", "p.urdf");
  const auto sensor = chain.PayloadBeyond("sensor");
  ASSERT_TRUE(sensor);
  EXPECT_EQ(sensor->link_index, 1);
  EXPECT_LT((sensor->X_LS.translation() - Eigen::Vector3d(0, 0, 0.4)).norm(), 1e-15);
  EXPECT_TRUE(sensor->X_LS.linear().isApprox(
      Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix(), 1e-15));
  // The sensor is massless; the hand's frame is 0.05 m out along its z. Not the finger (movable).
  ExpectHandAndPad(sensor->inertial_S, Eigen::Vector3d(0, 0, 0.05));

  const auto hand = chain.PayloadBeyond("hand");
  ASSERT_TRUE(hand);
  ExpectHandAndPad(hand->inertial_S, Eigen::Vector3d::Zero());

  const auto pad = chain.PayloadBeyond("pad");
  ASSERT_TRUE(pad);
  EXPECT_DOUBLE_EQ(pad->inertial_S.mass_kg, 0.5);
  EXPECT_LT(pad->inertial_S.p_LC.norm(), 1e-15);
  EXPECT_LT(pad->inertial_S.I_C_L.norm(), 1e-15);
}

TEST(UrdfLoaderTest, PayloadBeyondTheLastChainLinkIsAllItCarries) {
  const KinematicChain chain = KinematicChain::FromUrdfString(kPayloadUrdf, "base", "tip", "p.urdf");
  const auto arm = chain.PayloadBeyond("arm");
  ASSERT_TRUE(arm);
  EXPECT_EQ(arm->link_index, 1);
  EXPECT_TRUE(arm->X_LS.isApprox(Eigen::Isometry3d::Identity()));
  EXPECT_DOUBLE_EQ(arm->inertial_S.mass_kg, chain.links()[1].inertial.mass_kg);
  EXPECT_LT((arm->inertial_S.p_LC - chain.links()[1].inertial.p_LC).norm(), 1e-15);
  EXPECT_LT((arm->inertial_S.I_C_L - chain.links()[1].inertial.I_C_L).norm(), 1e-15);
  const auto tip = chain.PayloadBeyond("tip");  // massless, on the path
  ASSERT_TRUE(tip);
  EXPECT_DOUBLE_EQ(tip->inertial_S.mass_kg, 0);
  EXPECT_LT((tip->X_LS.translation() - Eigen::Vector3d(0, 0, 0.6)).norm(), 1e-15);
}

TEST(UrdfLoaderTest, NoPayloadAboveAMovableJointOrOutsideTheChain) {
  const KinematicChain payload = KinematicChain::FromUrdfString(kPayloadUrdf, "base", "tip", "p.urdf");
  EXPECT_FALSE(payload.PayloadBeyond("base"));    // j1 below it
  EXPECT_FALSE(payload.PayloadBeyond("finger"));  // on a movable side branch
  EXPECT_FALSE(payload.PayloadBeyond("nope"));
  // In kMergeUrdf, j2 hangs off l1_ext, merged into l1: neither carries a rigid payload; the world
  // link above the base is not part of the chain.
  const KinematicChain merge = KinematicChain::FromUrdfString(kMergeUrdf, "base", "tool", "m.urdf");
  EXPECT_FALSE(merge.PayloadBeyond("l1_ext"));
  EXPECT_FALSE(merge.PayloadBeyond("l1"));
  EXPECT_FALSE(merge.PayloadBeyond("world"));
  // The base's side branch is rigid: the mount, 1 kg at its frame.
  const auto mount = merge.PayloadBeyond("mount");
  ASSERT_TRUE(mount);
  EXPECT_EQ(mount->link_index, 0);
  EXPECT_DOUBLE_EQ(mount->inertial_S.mass_kg, 1);
  EXPECT_LT((mount->X_LS.translation() - Eigen::Vector3d(0.2, 0, 0)).norm(), 1e-15);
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

// Meshes load as convex hulls (mesh_test.cpp); one that is not there fails naming the link.
TEST(UrdfLoaderTest, RejectsMissingMeshNamingTheLink) {
  const std::string urdf = ReplaceFirst(kMergeUrdf, R"(<geometry><cylinder radius="0.05" length="0.4"/>)",
                                   R"(<geometry><mesh filename="l1.stl"/>)");
  ExpectModelError(urdf, "base", "tool", {"link 'l1'", "collision mesh 'l1.stl' not found"});
}

TEST(UrdfLoaderTest, RejectsRevoluteJointWithoutLimit) {
  const std::string urdf =
      ReplaceFirst(kMergeUrdf, R"(<limit lower="-0.5" upper="0.5" effort="20" velocity="2"/>)", "");
  ExpectModelError(urdf, "base", "tool", {"j2", "limits"});
}

TEST(UrdfLoaderTest, RejectsEmptyOrInvertedLimits) {
  const std::string urdf =
      ReplaceFirst(kMergeUrdf, R"(lower="-0.5" upper="0.5")", R"(lower="0.5" upper="-0.5")");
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
  const std::string continuous = ReplaceFirst(kMergeUrdf, R"(name="j2" type="revolute")",
                                         R"(name="j2" type="continuous")");
  ExpectModelError(continuous, "base", "tool", {"joint 'j2'", "continuous"});
  const std::string floating =
      ReplaceFirst(kMergeUrdf, R"(name="j1" type="revolute")", R"(name="j1" type="floating")");
  ExpectModelError(floating, "base", "tool", {"joint 'j1'", "floating"});
  const std::string planar =
      ReplaceFirst(kMergeUrdf, R"(name="j1" type="revolute")", R"(name="j1" type="planar")");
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

// Whether p lies inside one of the link's collision shapes (boxes, cylinders, spheres, hulls).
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
      case CollisionShape::Kind::kConvex: {  // behind every face
        bool inside = true;
        for (const auto& t : shape.hull->triangles) {
          const Eigen::Vector3d& a = shape.hull->vertices[t[0]];
          const Eigen::Vector3d n = (shape.hull->vertices[t[1]] - a).cross(shape.hull->vertices[t[2]] - a);
          inside = inside && n.dot(p_S - a) <= 0;
        }
        if (inside) return true;
        break;
      }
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

// Every link of a robot model file: mass, cylinder or sphere shapes of radius in [min, max], a
// body that could exist, its centre of mass inside its shapes.
void ExpectPhysicalLinks(const KinematicChain& chain, double min_radius_m, double max_radius_m) {
  for (const ChainLink& link : chain.links()) {
    SCOPED_TRACE(link.name);
    EXPECT_GT(link.inertial.mass_kg, 0.1);
    EXPECT_FALSE(link.collisions.empty());
    for (const CollisionShape& shape : link.collisions) {
      EXPECT_NE(shape.kind, CollisionShape::Kind::kBox);  // cylinders and spheres only
      EXPECT_GE(shape.radius_m, min_radius_m);
      EXPECT_LE(shape.radius_m, max_radius_m);
    }
    // Positive principal moments obeying the triangle inequality: a body that could exist.
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(link.inertial.I_C_L);
    const Eigen::Vector3d moments = eigen.eigenvalues();
    EXPECT_GT(moments.minCoeff(), 0);
    EXPECT_LE(moments(2), moments(0) + moments(1) + 1e-15);
    EXPECT_TRUE(InsideSomeShape(link, link.inertial.p_LC)) << link.inertial.p_LC.transpose();
  }
}

// Bullet's URDF importer mishandles rotated inertial frames and off-diagonal inertias, so a model
// file must have neither. Checked on the text, where the loader cannot hide it; returns the count.
int ExpectInertialsDiagonalWithoutRotation(const std::string& path) {
  const std::string urdf = ReadFile(path);
  int inertials = 0;
  for (std::size_t at = urdf.find("<inertial>\n"); at != std::string::npos;
       at = urdf.find("<inertial>\n", at + 1)) {
    ++inertials;
    const std::string block = urdf.substr(at, urdf.find("</inertial>", at) - at);
    EXPECT_TRUE(Contains(block, "rpy=\"0 0 0\"")) << block;
    EXPECT_TRUE(Contains(block, "ixy=\"0\" ixz=\"0\"")) << block;
    EXPECT_TRUE(Contains(block, "iyz=\"0\"")) << block;
  }
  EXPECT_EQ(urdf.find("<mesh"), std::string::npos);
  return inertials;
}

TEST(UrdfLwrModelTest, EveryLinkHasPhysicalMassPropertiesAndShapes) {
  ExpectPhysicalLinks(KinematicChain::FromUrdfFile(kLwrPath, "lwr_base", "lwr_ee"), 0.02, 0.07);
}

TEST(UrdfLwrModelTest, InertialsAreDiagonalWithoutRotationForBullet) {
  EXPECT_EQ(ExpectInertialsDiagonalWithoutRotation(kLwrPath), 9);  // base, seven links, grasp point
}

// --- the UR5 mobile manipulator's model file ---------------------------------------------------

const std::string kUr5Path = std::string(AJAR_SOURCE_DIR) + "/worlds/robots/ur5_mobile.urdf";

constexpr double kDeg = M_PI / 180;

KinematicChain Ur5() { return KinematicChain::FromUrdfFile(kUr5Path, "base_link", "grasp_point"); }

// The ready posture stated at the top of the file, deg.
VectorJ Ur5Ready() {
  VectorJ q(6);
  q << -21, -104, 95, 9, 69, 0;
  return q * kDeg;
}

TEST(UrdfUr5ModelTest, HasTheUr5StructureMassesAndLimits) {
  const KinematicChain chain = Ur5();
  ASSERT_EQ(chain.num_joints(), 6);
  const std::vector<std::string> joints{"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                                        "wrist_1_joint",      "wrist_2_joint",       "wrist_3_joint"};
  const std::vector<std::string> links{"base_link",    "shoulder_link", "upper_arm_link",
                                       "forearm_link", "wrist_1_link",  "wrist_2_link",
                                       "wrist_3_link"};
  // UR's link masses; wrist_3_link carries the 0.9 kg hand (ft_sensor and grasp_point are massless).
  const std::vector<double> masses{4.0, 3.7, 8.393, 2.275, 1.219, 1.219, 0.1879 + 0.9};
  // Conservative software limits (see the file's header), deg.
  const std::vector<double> lower{-180, -180, 15, -135, 15, -270};
  const std::vector<double> upper{180, 0, 165, 135, 165, 270};
  const std::vector<double> effort{150, 150, 150, 28, 28, 28};
  ASSERT_EQ(chain.links().size(), links.size());
  for (std::size_t i = 0; i < links.size(); ++i) {
    EXPECT_EQ(chain.links()[i].name, links[i]);
    EXPECT_NEAR(chain.links()[i].inertial.mass_kg, masses[i], 1e-12) << links[i];
  }
  for (std::size_t i = 0; i < joints.size(); ++i) {
    SCOPED_TRACE(joints[i]);
    const ChainJoint& joint = chain.joints()[i];
    EXPECT_EQ(joint.name, joints[i]);
    EXPECT_NEAR(joint.lower, lower[i] * kDeg, 1e-15);
    EXPECT_NEAR(joint.upper, upper[i] * kDeg, 1e-15);
    EXPECT_DOUBLE_EQ(joint.effort_limit, effort[i]);
    EXPECT_DOUBLE_EQ(joint.velocity_limit, 3.15);
  }
  // The grasp point: d6 = 0.0823 m to the flange, 0.14 m on, along wrist_3's y; its z along it.
  EXPECT_LT((chain.X_LE().translation() - Eigen::Vector3d(0, 0.2223, 0)).norm(), 1e-15);
  EXPECT_LT((chain.X_LE().linear().col(2) - Eigen::Vector3d::UnitY()).norm(), 1e-15);
  EXPECT_EQ(chain.links()[6].collisions.size(), 2u);  // wrist_3 and the hand
}

TEST(UrdfUr5ModelTest, ZeroConfigurationIsTheDhOne) {
  // All joints at 0: upper arm and forearm along +x, a2 + a3 = 0.81725 m out; the wrist offsets
  // d4 = 0.10915 m along +y; wrist 2's d5 = 0.09465 m down; the flange d6 along +y, the grasp point
  // 0.14 m beyond. Base frame A at the origin.
  const KinematicChain chain = Ur5();
  KinematicsData data(chain);
  ForwardKinematics(chain, Eigen::Isometry3d::Identity(), VectorJ::Zero(6), &data);
  const Eigen::Vector3d p_AE(0.425 + 0.39225, 0.10915 + 0.0823 + 0.14, 0.089159 - 0.09465);
  EXPECT_LT((data.X_WE.translation() - p_AE).norm(), 1e-12) << data.X_WE.translation().transpose();
}

TEST(UrdfUr5ModelTest, ReadyPostureReachesForwardAtHandleHeightInsideTheLimits) {
  const KinematicChain chain = Ur5();
  const VectorJ q = Ur5Ready();
  for (int i = 0; i < 6; ++i) {
    const ChainJoint& joint = chain.joints()[static_cast<std::size_t>(i)];
    EXPECT_GE(std::min(q[i] - joint.lower, joint.upper - q[i]), 54 * kDeg - 1e-14) << joint.name;
  }
  // The platform frame P at the origin, the arm's base 0.15 m forward on its 0.38 m top.
  Eigen::Isometry3d X_PA = Eigen::Isometry3d::Identity();
  X_PA.translation() = Eigen::Vector3d(0.15, 0, 0.38);
  KinematicsData data(chain);
  ForwardKinematics(chain, X_PA, q, &data);
  // The figures stated in the file, to their last digit.
  EXPECT_LT((data.X_WE.translation() - Eigen::Vector3d(0.67712, -0.00009, 0.84825)).norm(), 1e-5)
      << data.X_WE.translation().transpose();
  // wrist_1 = -(lift + elbow) and wrist_2 = 90 deg + pan: the flange axis exactly along +x.
  EXPECT_LT((data.X_WE.linear().col(2) - Eigen::Vector3d::UnitX()).norm(), 1e-12);
  EXPECT_LT((data.a_WJ[4] + Eigen::Vector3d::UnitZ()).norm(), 1e-12);  // wrist 2's axis down
  EXPECT_NEAR(data.X_WL[3].translation().z(), 0.8815, 1e-4);           // the elbow
  const Eigen::Vector3d p_wrist = data.X_WL[5].translation();           // from the pan axis
  EXPECT_NEAR(std::hypot(p_wrist.x() - 0.15, p_wrist.y()), 0.3048, 1e-4);
}

TEST(UrdfUr5ModelTest, EveryLinkHasPhysicalMassPropertiesAndShapes) {
  ExpectPhysicalLinks(Ur5(), 0.04, 0.075);
}

TEST(UrdfUr5ModelTest, InertialsAreDiagonalWithoutRotationForBullet) {
  // The platform, the arm's base, six links and the hand.
  EXPECT_EQ(ExpectInertialsDiagonalWithoutRotation(kUr5Path), 9);
}

TEST(UrdfUr5ModelTest, MergedInertiasStayDiagonalInTheLinkFramesForBullet) {
  // sim/physics/src/bullet_world.cpp (DiagonalInertia) rejects a merged link whose inertia has off-diagonal
  // terms above 1e-6 of its norm; the hand's COM on the flange axis keeps wrist_3's exact.
  const KinematicChain chain = Ur5();
  for (const ChainLink& link : chain.links()) {
    const Eigen::Matrix3d& I = link.inertial.I_C_L;
    const Eigen::Matrix3d off = I - Eigen::Matrix3d(I.diagonal().asDiagonal());
    EXPECT_LE(off.norm(), 1e-15 * I.norm()) << link.name << "\n" << I;
  }
}

TEST(UrdfUr5ModelTest, TheWristSensorCarriesTheHand) {
  const KinematicChain chain = Ur5();
  const auto sensor = chain.PayloadBeyond("ft_sensor");
  ASSERT_TRUE(sensor);
  EXPECT_EQ(sensor->link_index, 6);
  // At the flange (d6 along wrist_3's y), its z along the flange axis.
  EXPECT_LT((sensor->X_LS.translation() - Eigen::Vector3d(0, 0.0823, 0)).norm(), 1e-15);
  EXPECT_LT((sensor->X_LS.linear().col(2) - Eigen::Vector3d::UnitY()).norm(), 1e-15);
  // The hand: 0.9 kg, COM 0.06 m out, a solid cylinder r = 0.04 m, l = 0.12 m:
  // I_xx = I_yy = m (3 r^2 + l^2) / 12 = 0.00144, I_zz = m r^2 / 2 = 0.00072 kg m^2.
  EXPECT_DOUBLE_EQ(sensor->inertial_S.mass_kg, 0.9);
  EXPECT_LT((sensor->inertial_S.p_LC - Eigen::Vector3d(0, 0, 0.06)).norm(), 1e-15);
  const Eigen::Matrix3d I = Eigen::Vector3d(0.00144, 0.00144, 0.00072).asDiagonal();
  EXPECT_LT((sensor->inertial_S.I_C_L - I).norm(), 1e-15) << sensor->inertial_S.I_C_L;
  // The grasp point is 0.14 m beyond the sensor.
  const auto grasp = chain.FindFrame("grasp_point");
  ASSERT_TRUE(grasp);
  EXPECT_LT(((sensor->X_LS.inverse() * grasp->second).translation() - Eigen::Vector3d(0, 0, 0.14))
                .norm(),
            1e-15);
}

// The shipped Panda-class arm (worlds/robots/panda.urdf, written by scripts/make_panda_meshes.py).
TEST(PandaUrdfTest, KinematicsFollowTheCraigDhTable) {
  // At q = 0 the Panda stands straight up: J2 at 0.333 m, the elbow offset 0.0825 m out and back,
  // the wrist 0.088 m out at 0.333 + 0.316 + 0.384 = 1.033 m, the flange 0.107 m below it pointing
  // down (its x along W's x). The hand's frame: the flange's pitched 45 deg about its y axis, at
  // (-0.065 / 2 sin 45 deg, 0, 0.02) in it; the grasp point 0.1034 m along the hand's z.
  const KinematicChain chain = KinematicChain::FromUrdfFile(
      std::string(AJAR_SOURCE_DIR) + "/worlds/robots/panda.urdf", "panda_link0", "panda_grasp");
  ASSERT_EQ(chain.num_joints(), 7);
  KinematicsData data(chain);
  ForwardKinematics(chain, Eigen::Isometry3d::Identity(), VectorJ::Zero(7), &data);
  const double s45 = std::sqrt(0.5);
  const Eigen::Vector3d p_FG(-0.0325 * s45 + 0.1034 * s45, 0, 0.02 + 0.1034 * s45);  // in the flange
  const Eigen::Vector3d p_WG = Eigen::Vector3d(0.088, 0, 1.033 - 0.107) +
                               Eigen::Vector3d(p_FG.x(), -p_FG.y(), -p_FG.z());
  EXPECT_TRUE(data.X_WE.translation().isApprox(p_WG, 1e-6)) << data.X_WE.translation().transpose();
  EXPECT_TRUE(data.X_WE.linear().col(2).isApprox(Eigen::Vector3d(s45, 0, -s45), 1e-12));
  EXPECT_TRUE(data.p_WJ[3].isApprox(Eigen::Vector3d(0.0825, 0, 0.649), 1e-12));
  EXPECT_TRUE(data.p_WJ[4].isApprox(Eigen::Vector3d(0, 0, 1.033), 1e-12));
  EXPECT_TRUE(data.p_WJ[6].isApprox(Eigen::Vector3d(0.088, 0, 1.033), 1e-12));
  // Link 7 with the hand stays diagonal in its axes (the simulator takes no other inertia; its
  // test: off-diagonal norm below 1e-6 of the whole).
  const Eigen::Matrix3d& I7 = chain.links()[7].inertial.I_C_L;
  EXPECT_LT((I7 - Eigen::Matrix3d(I7.diagonal().asDiagonal())).norm(), 1e-6 * I7.norm());
  // Every link a hull; the hand's body and fingers fold into link 7.
  for (int i = 0; i <= 7; ++i) {
    ASSERT_FALSE(chain.links()[static_cast<std::size_t>(i)].collisions.empty()) << i;
    for (const CollisionShape& shape : chain.links()[static_cast<std::size_t>(i)].collisions)
      EXPECT_EQ(shape.kind, CollisionShape::Kind::kConvex) << i;
  }
  EXPECT_EQ(chain.links()[7].collisions.size(), 4u);
  EXPECT_NEAR(chain.effort_limits()[4], 12, 0);
  EXPECT_NEAR(chain.limits().upper[3], -0.0698, 0);
}

}  // namespace
}  // namespace ajar::geometry
