// A tool on a chain's flange (KinematicChain::FromUrdfFileWithTool): the tool takes the place of
// the hand the description carries below the mount link, joins the last link with its mass and
// shapes, holds its own joints at zero, and its grasp link is the end-effector. Worked by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "ajar/geometry/kinematic_chain.h"
#include "test_text.h"

namespace ajar::geometry {
namespace {

using test_support::Contains;

// base -(j1, about z, 0.1 m up)- link1 -(fixed, 0.4 m up)- flange -(fixed)- old_hand -(fixed)-
// old_tcp: a one-joint arm carrying a 0.5 kg hand of its own below its flange.
constexpr char kArmUrdf[] = R"(<robot name="arm">
  <link name="base"/>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="link1"/><origin xyz="0 0 0.1"/><axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="50" velocity="1"/>
  </joint>
  <link name="link1">
    <inertial><origin xyz="0 0 0.2"/><mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.001"/></inertial>
    <collision><origin xyz="0 0 0.2"/><geometry><cylinder radius="0.04" length="0.4"/></geometry></collision>
  </link>
  <joint name="flange_joint" type="fixed">
    <parent link="link1"/><child link="flange"/><origin xyz="0 0 0.4"/>
  </joint>
  <link name="flange"/>
  <joint name="old_hand_joint" type="fixed">
    <parent link="flange"/><child link="old_hand"/><origin xyz="0 0 0.02"/>
  </joint>
  <link name="old_hand">
    <inertial><mass value="0.5"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
    <collision><geometry><sphere radius="0.03"/></geometry></collision>
  </link>
  <joint name="old_tcp_joint" type="fixed">
    <parent link="old_hand"/><child link="old_tcp"/><origin xyz="0 0 0.05"/>
  </joint>
  <link name="old_tcp"/>
</robot>)";

// t_base (0.6 kg, its centre 0.02 m out) with a prismatic finger (0.1 kg, at 0.01 m across and
// 0.05 m out at its zero) and the grasp frame t_tcp 0.08 m out.
constexpr char kToolUrdf[] = R"(<robot name="tool">
  <link name="t_base">
    <inertial><origin xyz="0 0 0.02"/><mass value="0.6"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
    <collision><origin xyz="0 0 0.02"/><geometry><box size="0.08 0.04 0.04"/></geometry></collision>
  </link>
  <joint name="t_finger_joint" type="prismatic">
    <parent link="t_base"/><child link="t_finger"/><origin xyz="0.01 0 0.05"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="0.04" effort="20" velocity="0.1"/>
  </joint>
  <link name="t_finger">
    <inertial><mass value="0.1"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
    <collision><geometry><box size="0.01 0.02 0.04"/></geometry></collision>
  </link>
  <joint name="t_tcp_joint" type="fixed">
    <parent link="t_base"/><child link="t_tcp"/><origin xyz="0 0 0.08"/>
  </joint>
  <link name="t_tcp"/>
</robot>)";

std::string WriteFile(const std::string& name, const std::string& text) {
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream(path) << text;
  return path;
}

// The tool mounted 0.01 m out from the flange, turned 90 deg about the flange's z axis.
ToolMount Mount(const std::string& tool_path, const std::string& grasp_link = "t_tcp") {
  ToolMount mount;
  mount.urdf_path = tool_path;
  mount.X_MT = Eigen::Translation3d(0, 0, 0.01) *
               Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ());
  mount.grasp_link = grasp_link;
  return mount;
}

TEST(ToolMountTest, TheToolTakesThePlaceOfTheHandBelowTheMount) {
  const std::string arm = WriteFile("ajar_tool_arm.urdf", kArmUrdf);
  const std::string tool = WriteFile("ajar_tool_tool.urdf", kToolUrdf);
  const KinematicChain chain =
      KinematicChain::FromUrdfFileWithTool(arm, "base", "flange", Mount(tool));
  ASSERT_EQ(chain.num_joints(), 1);
  const ChainLink& last = chain.links()[1];
  // link1 1 kg + t_base 0.6 kg + t_finger 0.1 kg; old_hand is gone.
  EXPECT_DOUBLE_EQ(last.inertial.mass_kg, 1.7);
  EXPECT_FALSE(chain.FindFrame("old_hand"));
  EXPECT_FALSE(chain.FindFrame("old_tcp"));
  // Centres in link1's frame: link1 (0, 0, 0.2); t_base 0.4 + 0.01 + 0.02 up; the finger at
  // Rz(90) (0.01, 0, 0.05) + (0, 0, 0.41) = (0, 0.01, 0.46).
  const Eigen::Vector3d p_LC((0 + 0 + 0) / 1.7, (0.1 * 0.01) / 1.7,
                             (1 * 0.2 + 0.6 * 0.43 + 0.1 * 0.46) / 1.7);
  EXPECT_LT((last.inertial.p_LC - p_LC).norm(), 1e-15);
  // The cylinder, the palm box and the finger box; not the old hand's sphere.
  ASSERT_EQ(last.collisions.size(), 3u);
  EXPECT_EQ(last.collisions[1].kind, CollisionShape::Kind::kBox);
  EXPECT_LT((last.collisions[1].X_LS.translation() - Eigen::Vector3d(0, 0, 0.43)).norm(), 1e-15);
  EXPECT_LT((last.collisions[2].X_LS.translation() - Eigen::Vector3d(0, 0.01, 0.46)).norm(), 1e-15);
  // E: the grasp frame 0.4 + 0.01 + 0.08 up, turned with the tool.
  EXPECT_LT((chain.X_LE().translation() - Eigen::Vector3d(0, 0, 0.49)).norm(), 1e-15);
  EXPECT_TRUE(chain.X_LE().linear().isApprox(
      Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix(), 1e-15));
  // What hangs below the flange is the tool alone: a wrist sensor there carries 0.7 kg.
  const auto payload = chain.PayloadBeyond("flange");
  ASSERT_TRUE(payload);
  EXPECT_DOUBLE_EQ(payload->inertial_S.mass_kg, 0.7);
  const auto finger = chain.FindFrame("t_finger");
  ASSERT_TRUE(finger);
  EXPECT_EQ(finger->first, 1);

  // Without a tool the description's own hand is the end-effector's, as before.
  const KinematicChain own = KinematicChain::FromUrdfFile(arm, "base", "old_tcp");
  EXPECT_DOUBLE_EQ(own.links()[1].inertial.mass_kg, 1.5);
  EXPECT_LT((own.X_LE().translation() - Eigen::Vector3d(0, 0, 0.47)).norm(), 1e-15);
}

// Expects FromUrdfFileWithTool to throw ModelError naming `file` and containing `what`.
void ExpectToolError(const std::string& arm, const std::string& tool_text,
                     const std::string& grasp_link, const std::string& what) {
  const std::string tool = WriteFile("ajar_tool_broken.urdf", tool_text);
  try {
    KinematicChain::FromUrdfFileWithTool(arm, "base", "flange", Mount(tool, grasp_link));
    ADD_FAILURE() << "no ModelError";
  } catch (const ModelError& e) {
    EXPECT_EQ(e.file(), tool);
    EXPECT_TRUE(Contains(e.what(), what)) << e.what();
  }
}

TEST(ToolMountTest, RejectsToolsItCannotMountNamingTheToolsFile) {
  const std::string arm = WriteFile("ajar_tool_arm.urdf", kArmUrdf);
  ExpectToolError(arm, kToolUrdf, "nope", "grasp link 'nope' is not a link of the tool");
  std::string clash = kToolUrdf;  // the finger named as the arm's link
  clash.replace(clash.find("t_finger\"/><origin"), 8, "link1");
  clash.replace(clash.find("<link name=\"t_finger\">"), 21, "<link name=\"link1\">");
  ExpectToolError(arm, clash, "t_tcp",
                  "link 'link1' has the name of a link of the robot it is mounted on");
  std::string floating = kToolUrdf;
  floating.replace(floating.find("type=\"prismatic\""), 16, "type=\"floating\"");
  ExpectToolError(arm, floating, "t_tcp",
                  "joint 't_finger_joint': a tool's joints are held at zero");
}

}  // namespace
}  // namespace ajar::geometry
