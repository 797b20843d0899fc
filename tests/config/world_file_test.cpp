#include "ajar/config/world_file.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <type_traits>

#include "ajar/robot/robot_model.h"
#include "test_worlds.h"

namespace ajar::config {

using robot::Actuation;
using robot::RobotSpec;
using robot::Actuation;
using robot::RobotSpec;

namespace {

using sim::testing::DefaultWorldPath;
using sim::testing::SourcePath;

TEST(WorldFileTest, ReadsTheDefaultWorld) {
  const WorldSpec world = LoadWorldFile(DefaultWorldPath());
  ASSERT_EQ(world.mechanisms.size(), 3u);
  EXPECT_EQ(world.mechanisms[0].name, "cupboard_door");
  EXPECT_EQ(world.mechanisms[0].type, MechanismSpec::Type::kRevolute);
  EXPECT_NEAR(world.mechanisms[0].target, 80.0 * M_PI / 180.0, 1e-12);  // target_deg: 80
  EXPECT_DOUBLE_EQ(world.mechanisms[1].target, 0.30);
  EXPECT_DOUBLE_EQ(world.mechanisms[2].inertial.mass_kg, 5.0);
  EXPECT_EQ(world.mechanisms[2].axis_W, Eigen::Vector3d::UnitZ());
  EXPECT_DOUBLE_EQ(world.time_step_s, 0.001);
  EXPECT_EQ(world.robot.seed_posture_rad.size(), 7u);
  EXPECT_NEAR(world.robot.seed_posture_rad[1], 40.0 * M_PI / 180.0, 1e-12);
  EXPECT_TRUE(std::filesystem::exists(world.robot.urdf_path)) << world.robot.urdf_path;
  // The parameter file the world names.
  EXPECT_EQ(world.params.estimator.window_size, 100);
  EXPECT_DOUBLE_EQ(world.params.estimator.deadband_m_per_s, 0.003);
  EXPECT_DOUBLE_EQ(world.params.joint.kappa_d_N_per_s, 200);
  EXPECT_DOUBLE_EQ(world.params.force_limit.limit_N, 60);
  EXPECT_DOUBLE_EQ(world.params.pinv_damping, 0.01);
  EXPECT_NEAR(world.params.null_space.max_speed_rad_per_s, 10 * M_PI / 180, 1e-12);  // max_speed_deg_per_s
  EXPECT_DOUBLE_EQ(world.params.impedance.stiffness_Nm_per_rad, 500);
  EXPECT_DOUBLE_EQ(world.params.impedance.damping_ratio, 0.7);
  EXPECT_TRUE(world.params.startup_search.enabled);
  EXPECT_NEAR(world.params.startup_search.max_cone_rad, 150 * M_PI / 180, 1e-12);
  EXPECT_NEAR(world.params.startup_search.cone_rate_rad_per_s, 30 * M_PI / 180, 1e-12);
  EXPECT_DOUBLE_EQ(world.params.give_up.time_s, 4.0);
  EXPECT_DOUBLE_EQ(world.params.give_up.travel_m, 0.02);
  EXPECT_EQ(world.FindMechanism("sash"), 2);
  EXPECT_FALSE(world.FindMechanism("oven"));
}

TEST(MechanismSpecTest, HandleRadiusIsTheHandlesDistanceFromTheJointAxis) {
  MechanismSpec spec;
  spec.type = MechanismSpec::Type::kRevolute;
  spec.p_WA = Eigen::Vector3d(1, 2, 0);
  spec.axis_W = Eigen::Vector3d(0, 0, 1);
  spec.p_WH = Eigen::Vector3d(1.3, 2.4, 0.9);  // 0.3, 0.4 off the axis: 0.5 m; its height is along it
  EXPECT_NEAR(spec.handle_radius_m(), 0.5, 1e-15);
  spec.type = MechanismSpec::Type::kContinuous;
  EXPECT_NEAR(spec.handle_radius_m(), 0.5, 1e-15);
  spec.type = MechanismSpec::Type::kPrismatic;  // a slide has no lever arm
  EXPECT_EQ(spec.handle_radius_m(), 0.0);
}

// The kitchen's left door: axis -z through (0.81, 0.45, 0.55), handle at (0.75, 0, 0.55). A
// quarter turn about -z takes the handle's offset from the axis (-0.06, -0.45) to (-0.45, 0.06):
// the handle at (0.36, 0.51, 0.55); the panel's frame turns with it.
TEST(MechanismSpecTest, OpeningMotionTurnsAboutTheAxisLineOrSlidesAlongIt) {
  const WorldSpec world = LoadWorldFile(sim::testing::KitchenWorldPath());
  const MechanismSpec& door = world.mechanisms.at(*world.FindMechanism("cupboard_left"));
  const Eigen::Vector3d p_WH = door.OpeningMotion_W(M_PI / 2) * door.p_WH;
  EXPECT_LT((p_WH - Eigen::Vector3d(0.36, 0.51, 0.55)).norm(), 1e-12) << p_WH.transpose();
  const Eigen::Isometry3d X_WM = door.X_WM_at(M_PI / 2);
  EXPECT_LT((X_WM.linear().col(0) - Eigen::Vector3d(0, -1, 0)).norm(), 1e-12);  // M's x was +x
  EXPECT_LT((X_WM * (door.X_WM.inverse() * door.p_WH) - p_WH).norm(), 1e-12);
  EXPECT_TRUE(door.OpeningMotion_W(0).isApprox(Eigen::Isometry3d::Identity(), 1e-15));
  // The drawer slides 0.3 m along -y.
  const MechanismSpec& drawer = world.mechanisms.at(*world.FindMechanism("drawer"));
  EXPECT_LT((drawer.OpeningMotion_W(0.3) * drawer.p_WH - Eigen::Vector3d(0.25, 0.50, 0.45)).norm(), 1e-12);
  EXPECT_TRUE(drawer.X_WM_at(0.3).linear().isApprox(drawer.X_WM.linear(), 1e-15));
}

TEST(WorldFileTest, ReadsTheMobileWorld) {
  const WorldSpec world = LoadWorldFile(sim::testing::MobileWorldPath());
  const RobotSpec& robot = world.robot;
  EXPECT_EQ(robot.model, "ur5_mobile");
  EXPECT_EQ(robot.actuation, Actuation::kVelocity);
  EXPECT_EQ(robot.ft_sensor_link, "ft_sensor");
  ASSERT_TRUE(robot.mobile_base);
  EXPECT_EQ(robot.mobile_base->platform_link, "mobile_base");
  EXPECT_DOUBLE_EQ(robot.mobile_base->max_speed_m_per_s, 0.3);
  EXPECT_NEAR(robot.mobile_base->max_yaw_rate_rad_per_s, 30 * M_PI / 180, 1e-12);
  EXPECT_DOUBLE_EQ(robot.servo.bandwidth_hz, 15);
  // The arm's base is the platform's start pose times the mount (0.15, 0, 0.38) of the URDF.
  EXPECT_LT((robot.mobile_base->X_WP.translation() - Eigen::Vector3d(-0.10, -0.35, 0)).norm(), 1e-12);
  EXPECT_LT((robot.X_WB.translation() - Eigen::Vector3d(0.05, -0.35, 0.38)).norm(), 1e-12);
  ASSERT_TRUE(world.params.mobile);
  EXPECT_DOUBLE_EQ(world.params.mobile->admittance.stiffness_N_per_m, 400);
  EXPECT_EQ(world.params.mobile->base.workspace.mode, controller::QualityMode::kAlways);
  EXPECT_EQ(world.params.mobile->zone.first_link, 3);
  EXPECT_TRUE(world.params.mobile->base.enabled);
  // The microwave's task starts the platform elsewhere; the others where the robot stands.
  const RobotSpec at_microwave = world.RobotForTask(*world.FindMechanism("microwave"));
  EXPECT_LT((at_microwave.mobile_base->X_WP.translation() - Eigen::Vector3d(-0.10, 1.10, 0)).norm(), 1e-12);
  EXPECT_LT((at_microwave.X_WB.translation() - Eigen::Vector3d(0.05, 1.10, 0.38)).norm(), 1e-12);
  EXPECT_EQ(world.RobotForTask(0).X_WB.matrix(), robot.X_WB.matrix());
}

// Writes the default world with one text substitution into a temporary file and loads it,
// returning the error message ("" if it loaded).
class BadWorldTest : public ::testing::Test {
 protected:
  std::string LoadWith(const std::string& from, const std::string& to,
                       const std::string& source = DefaultWorldPath()) {
    std::ifstream in(source);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << "test setup: '" << from << "' not in " << source;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    // Written to a temporary directory, so the world's relative paths are made absolute.
    for (const std::string& key : {std::string("urdf: "), std::string("params: "), std::string("side: ")}) {
      for (auto k = text.find(key); k != std::string::npos; k = text.find(key, k + key.size()))
        if (text[k + key.size()] != '/') text.insert(k + key.size(), SourcePath("worlds") + "/");
    }
    text_ = text;
    path_ = (std::filesystem::temp_directory_path() /
             ("ajar_bad_world_" +
              std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + ".yaml"))
                .string();
    std::ofstream(path_) << text;
    try {
      LoadWorldFile(path_);
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  }
  void TearDown() override { std::filesystem::remove(path_); }
  /// 1-based line of the first occurrence of `needle` in the file as written.
  int LineOf(const std::string& needle) const {
    const auto at = text_.find(needle);
    EXPECT_NE(at, std::string::npos) << needle;
    return 1 + static_cast<int>(std::count(text_.begin(), text_.begin() + static_cast<long>(at), '\n'));
  }
  std::string path_;
  std::string text_;
};

// Every message: "<file>:<line>: field '<path>': <what>".
void ExpectMessage(const std::string& message, const std::string& file, int line,
                   const std::string& field, const std::string& what) {
  EXPECT_NE(message.find(file + ":" + std::to_string(line) + ":"), std::string::npos) << message;
  EXPECT_NE(message.find("field '" + field + "'"), std::string::npos) << message;
  EXPECT_NE(message.find(what), std::string::npos) << message;
}

TEST_F(BadWorldTest, UnknownField) {
  const std::string msg = LoadWith("    mass_kg: 3.0\n    damping_Nms", "    mass_kg: 3.0\n    colour: red\n    damping_Nms");
  ExpectMessage(msg, path_, LineOf("colour"), "mechanisms[0].colour", "unknown field");
}

TEST_F(BadWorldTest, MissingField) {
  const std::string msg = LoadWith("    mass_kg: 3.0\n    damping_Nms", "    damping_Nms");
  ExpectMessage(msg, path_, LineOf("name: cupboard_door"), "mechanisms[0].mass_kg", "missing");
}

TEST_F(BadWorldTest, WrongType) {
  const std::string msg = LoadWith("    mass_kg: 3.0\n    damping_Nms", "    mass_kg: heavy\n    damping_Nms");
  ExpectMessage(msg, path_, LineOf("mass_kg: heavy"), "mechanisms[0].mass_kg", "expected a number, got 'heavy'");
}

TEST_F(BadWorldTest, OutOfRange) {
  const std::string msg = LoadWith("    mass_kg: 3.0\n    damping_Nms", "    mass_kg: -3.0\n    damping_Nms");
  ExpectMessage(msg, path_, LineOf("-3.0"), "mechanisms[0].mass_kg", "out of range");
}

TEST_F(BadWorldTest, NotANumber) {
  const std::string msg = LoadWith("time_step_s: 0.001", "time_step_s: .nan");
  ExpectMessage(msg, path_, LineOf(".nan"), "time_step_s", "finite");
}

TEST_F(BadWorldTest, SolverIterationsAreOptionalAndCounted) {
  EXPECT_EQ(LoadWorldFile(DefaultWorldPath()).solver_iterations, 10);  // not given: Bullet's 10
  EXPECT_EQ(LoadWith("time_step_s: 0.001", "time_step_s: 0.001\nsolver_iterations: 20"), "");
  EXPECT_EQ(LoadWorldFile(path_).solver_iterations, 20);
  const std::string zero =
      LoadWith("time_step_s: 0.001", "time_step_s: 0.001\nsolver_iterations: 0");
  ExpectMessage(zero, path_, LineOf("solver_iterations"), "solver_iterations", "out of range");
  const std::string half =
      LoadWith("time_step_s: 0.001", "time_step_s: 0.001\nsolver_iterations: 2.5");
  EXPECT_NE(half.find("field 'solver_iterations'"), std::string::npos) << half;
}

TEST_F(BadWorldTest, InfiniteValue) {
  const std::string msg = LoadWith("time_step_s: 0.001", "time_step_s: .inf");
  ExpectMessage(msg, path_, LineOf(".inf"), "time_step_s", "finite");
}

TEST_F(BadWorldTest, AngleWithoutUnit) {
  const std::string msg = LoadWith("    lower_deg: 0\n    upper_deg: 120", "    lower_deg: 0\n    upper: 2.0");
  EXPECT_NE(msg.find("field 'mechanisms[0].upper'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'upper_deg' or 'upper_rad'"), std::string::npos) << msg;
}

TEST_F(BadWorldTest, VectorOfWrongLength) {
  const std::string msg = LoadWith("point_m: [0.75, 0.0, 0.55]", "point_m: [0.75, 0.0]");
  ExpectMessage(msg, path_, LineOf("[0.75, 0.0]"), "mechanisms[0].handle.point_m", "expected a list of 3 numbers");
}

TEST_F(BadWorldTest, TargetBeyondTheJointLimit) {
  const std::string msg = LoadWith("target_m: 0.30", "target_m: 0.50");
  EXPECT_NE(msg.find("field 'mechanisms[1].task.target_m'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("out of range"), std::string::npos) << msg;
}

TEST_F(BadWorldTest, UnknownMechanismType) {
  const std::string msg = LoadWith("type: revolute", "type: hinge");
  ExpectMessage(msg, path_, LineOf("type: hinge"), "mechanisms[0].type", "expected 'revolute', 'prismatic' or 'continuous'");
}

TEST_F(BadWorldTest, DuplicateMechanismName) {
  const std::string msg = LoadWith("name: drawer ", "name: sash ");
  EXPECT_NE(msg.find("used twice"), std::string::npos) << msg;
}

TEST_F(BadWorldTest, InvalidYaml) {
  const std::string msg = LoadWith("time_step_s: 0.001", "time_step_s: [0.001");
  EXPECT_NE(msg.find("not valid YAML"), std::string::npos) << msg;
  EXPECT_NE(msg.find(path_ + ":"), std::string::npos) << msg;
}

TEST_F(BadWorldTest, MissingParamsFile) {
  const std::string msg = LoadWith("params: params/default.yaml", "params: params/nowhere.yaml");
  EXPECT_NE(msg.find("nowhere.yaml: cannot open file"), std::string::npos) << msg;
}

TEST_F(BadWorldTest, CrankWithLimits) {
  const std::string msg = LoadWith("    task: {target_turns: 1,", "    upper_deg: 360\n    task: {target_turns: 1,",
                                   sim::testing::KitchenWorldPath());
  ExpectMessage(msg, path_, LineOf("upper_deg: 360"), "mechanisms[9].upper_deg",
                "a continuous joint (a crank) has no limits");
}

TEST_F(BadWorldTest, CrankTargetInDegrees) {
  const std::string msg = LoadWith("target_turns: 1,", "target_deg: 360,", sim::testing::KitchenWorldPath());
  ExpectMessage(msg, path_, LineOf("target_deg: 360"), "mechanisms[9].task.target_deg", "given in turns");
}

TEST_F(BadWorldTest, HandleFarFromTheMovingBody) {
  // The door's panel spans x 0.81..0.83: a handle 0.5 m in front of it belongs to nothing.
  const std::string msg = LoadWith("point_m: [0.75, 0.0, 0.55]", "point_m: [0.31, 0.0, 0.55]");
  ExpectMessage(msg, path_, LineOf("[0.31, 0.0, 0.55]"), "mechanisms[0].handle.point_m",
                "the handle point is 0.5 m from the moving body, expected within 0.3 m");
}

TEST_F(BadWorldTest, HandlePointOffItsShape) {
  const std::string msg =
      LoadWith("point_m: [0.75, 0.0, 0.55]", "point_m: [0.75, 0.1, 0.55]", sim::testing::KitchenWorldPath());
  ExpectMessage(msg, path_, LineOf("[0.75, 0.1, 0.55]"), "mechanisms[0].handle.point_m",
                "from the handle's shape, expected within 0.03 m");
}

TEST_F(BadWorldTest, HandleOnTheHingeAxis) {
  const std::string msg = LoadWith("point_m: [0.75, 0.0, 0.55]", "point_m: [0.81, 0.45, 0.30]");
  ExpectMessage(msg, path_, LineOf("[0.81, 0.45, 0.30]"), "mechanisms[0].handle.point_m",
                "0 m from the joint axis, expected at least 0.02 m");
}

TEST_F(BadWorldTest, ShapeThatIsBothBoxAndCylinder) {
  const std::string msg = LoadWith("size_m: [0.40, 0.50, 0.60]", "size_m: [0.40, 0.50, 0.60]\n    radius_m: 0.2");
  ExpectMessage(msg, path_, LineOf("size_m: [0.40, 0.50, 0.60]"), "furniture[0].size_m",
                "give 'size_m' (a box) or 'radius_m' and 'length_m' (a cylinder), not both");
}

// `unmodelled` is optional (absent: false), true or false, nothing else.
TEST_F(BadWorldTest, UnmodelledFurnitureIsTrueOrFalse) {
  const std::string carcass = "    pose: {xyz_m: [1.035, 0.20, 0.55], rpy_deg: [0, 0, 0]}\n";
  EXPECT_EQ(LoadWith(carcass, carcass + "    unmodelled: true\n"), "");
  EXPECT_TRUE(LoadWorldFile(path_).furniture.at(0).unmodelled);
  EXPECT_EQ(LoadWith(carcass, carcass + "    unmodelled: false\n"), "");
  EXPECT_FALSE(LoadWorldFile(path_).furniture.at(0).unmodelled);
  EXPECT_FALSE(LoadWorldFile(DefaultWorldPath()).furniture.at(0).unmodelled);
  const std::string msg = LoadWith(carcass, carcass + "    unmodelled: yes\n");
  ExpectMessage(msg, path_, LineOf("unmodelled: yes"), "furniture[0].unmodelled",
                "expected true or false, got 'yes'");
}

// `scene`: another world's furniture and mechanisms, instead of the world's own.
TEST_F(BadWorldTest, ASceneComesInsteadOfFurnitureAndMechanisms) {
  const std::string msg =
      LoadWith("robot:", "scene: " + sim::testing::KitchenWorldPath() + "\nrobot:");
  ExpectMessage(msg, path_, LineOf("scene:"), "scene",
                "a world with a scene takes its furniture and mechanisms from it");
  const std::string scene_line = "scene: kitchen.yaml";
  const std::string missing =
      LoadWith(scene_line, "scene: nowhere.yaml", SourcePath("worlds/kitchen_mobile.yaml"));
  EXPECT_NE(missing.find("nowhere.yaml: cannot open file"), std::string::npos) << missing;
  const std::string nested = LoadWith(
      scene_line, "scene: " + SourcePath("worlds/kitchen_mobile.yaml"),
      SourcePath("worlds/kitchen_mobile.yaml"));
  ExpectMessage(nested, path_, LineOf("scene:"), "scene", "has a scene of its own");
}

TEST_F(BadWorldTest, UnknownRobotModel) {
  const std::string msg = LoadWith("model: lwr4", "model: ur5", sim::testing::KitchenWorldPath());
  ExpectMessage(msg, path_, LineOf("model: ur5"), "robot.model",
                "unknown robot model 'ur5', expected one of 'lwr4'");
}

TEST_F(BadWorldTest, RobotModelAndUrdfTogether) {
  const std::string msg = LoadWith("  urdf: robots/lwr4.urdf\n", "  urdf: robots/lwr4.urdf\n  model: lwr4\n");
  ExpectMessage(msg, path_, LineOf("urdf: "), "robot.urdf", "give 'model' (a shipped robot) or 'urdf'");
}

// robot.tool: the shipped hand on the LWR's flange, in place of the LWR's own hand (lwr_ee).
TEST_F(BadWorldTest, AShippedToolGoesOnAShippedArmsFlange) {
  ASSERT_EQ(LoadWith("model: lwr4\n", "model: lwr4\n  tool: parallel_jaw\n",
                     sim::testing::KitchenWorldPath()),
            "");
  const WorldSpec world = LoadWorldFile(path_);
  ASSERT_TRUE(world.robot.tool);
  EXPECT_EQ(world.robot.tool->model, "parallel_jaw");
  EXPECT_EQ(world.robot.tool->mount_link, "lwr_link7");
  EXPECT_EQ(world.robot.tool->mount.grasp_link, "parallel_jaw_tcp");
  EXPECT_EQ(world.robot.tool->mount.urdf_path,
            std::filesystem::path(SourcePath("worlds/robots/tools/parallel_jaw.urdf"))
                .lexically_normal()
                .string());
  const geometry::KinematicChain chain = robot::LoadRobotChain(world.robot);
  // The flange face 0.078 m out on link 7, the grasp point 0.095 m beyond it.
  EXPECT_LT((chain.X_LE().translation() - Eigen::Vector3d(0, 0, 0.173)).norm(), 1e-15);
  EXPECT_TRUE(chain.X_LE().linear().isIdentity(1e-15));
  // Link 7's own 0.25 kg and the hand's 0.80 kg; the LWR's own 0.9 kg hand is gone.
  EXPECT_NEAR(chain.links().back().inertial.mass_kg, 1.05, 1e-12);
  EXPECT_FALSE(chain.FindFrame("lwr_ee"));
  // A user's URDF for the same hand, mounted where the user says.
  ASSERT_EQ(LoadWith("model: lwr4\n",
                     "model: lwr4\n  tool: {urdf: robots/tools/parallel_jaw.urdf, grasp_link: "
                     "parallel_jaw_left_finger, mount_link: lwr_link7}\n",
                     sim::testing::KitchenWorldPath()),
            "");
  const geometry::KinematicChain user = robot::LoadRobotChain(LoadWorldFile(path_).robot);
  EXPECT_LT((user.X_LE().translation() - Eigen::Vector3d(0.03, 0, 0.085)).norm(), 1e-15);
}

TEST_F(BadWorldTest, AToolItCannotMountIsAnErrorAtItsField) {
  const std::string kitchen = sim::testing::KitchenWorldPath();
  const std::string unknown = LoadWith("model: lwr4\n", "model: lwr4\n  tool: claw\n", kitchen);
  ExpectMessage(unknown, path_, LineOf("tool: claw"), "robot.tool",
                "unknown tool 'claw', expected one of 'parallel_jaw'");
  const std::string mount = LoadWith(
      "model: lwr4\n", "model: lwr4\n  tool: {model: parallel_jaw, mount_link: flange}\n", kitchen);
  ExpectMessage(mount, path_, LineOf("tool: {"), "robot.tool.mount_link",
                "link 'flange' is not in ");
  const std::string both = LoadWith(
      "model: lwr4\n",
      "model: lwr4\n  tool: {model: parallel_jaw, urdf: robots/tools/parallel_jaw.urdf}\n",
      kitchen);
  ExpectMessage(both, path_, LineOf("tool: {"), "robot.tool", "give 'model' (a shipped tool) or");
  const std::string no_grasp = LoadWith(
      "model: lwr4\n", "model: lwr4\n  tool: {urdf: robots/tools/parallel_jaw.urdf}\n", kitchen);
  ExpectMessage(no_grasp, path_, LineOf("tool: {"), "robot.tool.grasp_link", "missing");
  const std::string grasp = LoadWith(
      "model: lwr4\n",
      "model: lwr4\n  tool: {urdf: robots/tools/parallel_jaw.urdf, grasp_link: tcp}\n", kitchen);
  ExpectMessage(grasp, path_, LineOf("tool: {"), "robot.tool",
                "parallel_jaw.urdf: grasp link 'tcp' is not a link of the tool");
}

TEST_F(BadWorldTest, NaNInASideField) {
  const std::string msg = LoadWith("  - name: drawer ", "  - name: cabinet\n    urdf: furniture/cabinet_door.urdf\n"
                                   "    pose: {xyz_m: [0.8, 0.6, 0.5], rpy_deg: [0, 0, 180]}\n"
                                   "    handle: {point_m: [0.07, -0.20, 0.0]}\n"
                                   "    damping_Nms_per_rad: .nan\n"
                                   "  - name: drawer ");
  ExpectMessage(msg, path_, LineOf(".nan"), "mechanisms[1].damping_Nms_per_rad", "expected a finite number");
}

TEST(WorldFileTest, ReadsTheKitchen) {
  const WorldSpec world = LoadWorldFile(sim::testing::KitchenWorldPath());
  ASSERT_GE(world.mechanisms.size(), 8u);
  EXPECT_EQ(world.robot.model, "lwr4");
  EXPECT_EQ(world.robot.urdf_path, SourcePath("worlds/robots/lwr4.urdf"));
  EXPECT_EQ(world.robot.base_link, "lwr_base");
  EXPECT_EQ(world.robot.ee_link, "lwr_ee");
  EXPECT_EQ(world.mechanisms[0].name, "cupboard_left");  // the main job's mechanism: a cupboard
  EXPECT_TRUE(world.mechanisms[0].handle_shape.has_value());

  const MechanismSpec& crank = world.mechanisms[*world.FindMechanism("crank")];
  EXPECT_EQ(crank.type, MechanismSpec::Type::kContinuous);
  EXPECT_DOUBLE_EQ(crank.target, 2 * M_PI);  // target_turns: 1
  EXPECT_TRUE(std::isinf(crank.lower) && crank.lower < 0);
  EXPECT_TRUE(std::isinf(crank.upper) && crank.upper > 0);
  ASSERT_EQ(crank.shapes.size(), 1u);
  EXPECT_EQ(crank.shapes[0].kind, geometry::CollisionShape::Kind::kCylinder);
  EXPECT_NEAR(crank.inertial.I_C_L(2, 2), 0.5 * 1.0 * 0.15 * 0.15, 1e-12);  // disc about its axis

  // The URDF cabinet, placed with yaw 180 deg at (0.82, -0.35, 0.55): its frame F maps x -> -x.
  const MechanismSpec& right = world.mechanisms[*world.FindMechanism("cupboard_right")];
  EXPECT_EQ(right.type, MechanismSpec::Type::kRevolute);
  EXPECT_EQ(right.urdf_path, SourcePath("worlds/furniture/cabinet_door.urdf"));
  EXPECT_LT((right.p_WA - Eigen::Vector3d(0.81, -0.60, 0.55)).norm(), 1e-12);  // hinge (0.01, 0.25, 0) in F
  EXPECT_LT((right.axis_W - Eigen::Vector3d::UnitZ()).norm(), 1e-12);
  EXPECT_LT((right.p_WH - Eigen::Vector3d(0.75, -0.15, 0.55)).norm(), 1e-12);
  EXPECT_LT((right.initial_direction_W - Eigen::Vector3d(-1, 0, 0)).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(right.inertial.mass_kg, 3.3);
  EXPECT_DOUBLE_EQ(right.inertial.I_C_L(0, 1), 0.00381818);  // the product of inertia is kept
  EXPECT_DOUBLE_EQ(right.upper, 2.0944);
  EXPECT_NEAR(right.target, 80 * M_PI / 180, 1e-12);
  EXPECT_DOUBLE_EQ(right.damping, 0.2);  // from the side file
  ASSERT_TRUE(right.handle_shape.has_value());
  // Handle shape: given in F at (0.07, -0.20, 0); in the door's frame M (the hinge) at (0.06, -0.45, 0).
  EXPECT_LT((right.handle_shape->X_LS.translation() - Eigen::Vector3d(0.06, -0.45, 0)).norm(), 1e-12);
  // The carcass (the URDF's base link) became furniture, in W.
  bool carcass = false;
  for (const FurnitureSpec& f : world.furniture) {
    if (f.name != "cupboard_right/carcass") continue;
    carcass = true;
    EXPECT_LT(((f.X_WF * f.shape.X_LS).translation() - Eigen::Vector3d(1.035, -0.35, 0.55)).norm(), 1e-12);
    EXPECT_EQ(f.shape.box_size_m, Eigen::Vector3d(0.40, 0.50, 0.60));
  }
  EXPECT_TRUE(carcass);
}

// A mechanism from a URDF written by the test, with its side fields inline.
class UrdfMechanismTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("ajar_urdf_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  // Returns the load error ("" if it loaded, then world_ holds it).
  std::string Load(const std::string& urdf_text) {
    std::ofstream((dir_ / "thing.urdf").string()) << urdf_text;
    world_path_ = (dir_ / "world.yaml").string();
    std::ofstream(world_path_) << "gravity_m_per_s2: [0, 0, -9.81]\ntime_step_s: 0.001\n"
                               << "params: " << SourcePath("worlds/params/default.yaml") << "\n"
                               << "robot:\n  model: lwr4\n"
                               << "  base_pose: {xyz_m: [0, 0, 0], rpy_deg: [0, 0, 0]}\n"
                               << "  seed_posture_deg: [0, 40, 0, 70, 0, -20, 0]\n"
                               << "mechanisms:\n"
                               << "  - name: thing\n"
                               << "    urdf: thing.urdf\n"
                               << "    pose: {xyz_m: [1, 0, 0], rpy_deg: [0, 0, 90]}\n"
                               << "    handle: {point_m: [0.1, 0.3, 0]}\n"
                               << "    damping_Nms_per_rad: 0.1\n    friction_Nm: 0.1\n"
                               << "    spring_Nm_per_rad: 0\n    preload_Nm: 0\n"
                               << "    task: {target_deg: 30, time_limit_s: 5, initial_direction: [1, 0, 0]}\n";
    try {
      world_ = LoadWorldFile(world_path_);
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  }
  // The URDF's joint and moving link, with `joints` extra text inside <robot>.
  static std::string Urdf(const std::string& joint_type, const std::string& inertial,
                          const std::string& extra = "") {
    return "<robot name='thing'><link name='base'/>"
           "<joint name='hinge' type='" + joint_type + "'><parent link='base'/><child link='leaf'/>"
           "<origin xyz='0 0.3 0' rpy='0 0 0'/><axis xyz='0 0 1'/>"
           "<limit lower='0' upper='1.5' effort='0' velocity='0'/></joint>"
           "<link name='leaf'>" + inertial +
           "<collision><origin xyz='0 -0.3 0'/><geometry><box size='0.02 0.6 0.5'/></geometry></collision>"
           "</link>" + extra + "</robot>";
  }
  static constexpr const char* kDiagonal =
      "<inertial><origin xyz='0 -0.3 0' rpy='0 0 0'/><mass value='2'/>"
      "<inertia ixx='0.1017' ixy='0' ixz='0' iyy='0.0417' iyz='0' izz='0.06'/></inertial>";
  void ExpectUrdfError(const std::string& message, const std::string& what) {
    // The world file's line of the `urdf` field, the field, the URDF file and what is wrong.
    EXPECT_NE(message.find(world_path_ + ":10: field 'mechanisms[0].urdf'"), std::string::npos) << message;
    EXPECT_NE(message.find((dir_ / "thing.urdf").string() + ": "), std::string::npos) << message;
    EXPECT_NE(message.find(what), std::string::npos) << message;
  }
  std::filesystem::path dir_;
  std::string world_path_;
  WorldSpec world_;
};

TEST_F(UrdfMechanismTest, ReadsAJointAndExpressesItInTheWorld) {
  ASSERT_EQ(Load(Urdf("revolute", kDiagonal)), "");
  const MechanismSpec& m = world_.mechanisms.at(0);
  // F at (1, 0, 0) turned 90 deg about z: F's y is -x in W.
  EXPECT_LT((m.p_WA - Eigen::Vector3d(0.7, 0, 0)).norm(), 1e-12);
  EXPECT_LT((m.p_WH - Eigen::Vector3d(0.7, 0.1, 0)).norm(), 1e-12);
  EXPECT_LT((m.initial_direction_W - Eigen::Vector3d(0, 1, 0)).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(m.upper, 1.5);
}

TEST_F(UrdfMechanismTest, RotatedInertiaIsExpressedInTheLinkFrame) {
  // The same inertia given in a frame turned 90 deg about x: iyy and izz swap.
  ASSERT_EQ(Load(Urdf("revolute", "<inertial><origin xyz='0 -0.3 0' rpy='1.5707963267948966 0 0'/>"
                                  "<mass value='2'/><inertia ixx='0.1017' ixy='0' ixz='0' iyy='0.06' "
                                  "iyz='0' izz='0.0417'/></inertial>")),
            "");
  const geometry::Inertial& in = world_.mechanisms.at(0).inertial;
  EXPECT_NEAR(in.I_C_L(0, 0), 0.1017, 1e-12);
  EXPECT_NEAR(in.I_C_L(1, 1), 0.0417, 1e-12);
  EXPECT_NEAR(in.I_C_L(2, 2), 0.06, 1e-12);
  EXPECT_NEAR(in.I_C_L(1, 2), 0.0, 1e-12);
  EXPECT_LT((in.p_LC - Eigen::Vector3d(0, -0.3, 0)).norm(), 1e-12);
}

TEST_F(UrdfMechanismTest, ContinuousJointBecomesACrank) {
  // A continuous joint's task is in turns.
  std::string urdf = Urdf("continuous", kDiagonal);
  ASSERT_NE(Load(urdf), "");  // target_deg is not a crank's target
  std::ofstream((dir_ / "thing.urdf").string()) << urdf;
  std::ifstream in(world_path_);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.replace(text.find("target_deg: 30"), 14, "target_turns: 2");
  std::ofstream(world_path_) << text;
  const WorldSpec world = LoadWorldFile(world_path_);
  EXPECT_EQ(world.mechanisms.at(0).type, MechanismSpec::Type::kContinuous);
  EXPECT_DOUBLE_EQ(world.mechanisms.at(0).target, 4 * M_PI);
}

TEST_F(UrdfMechanismTest, NotAUrdf) {
  ExpectUrdfError(Load("<robot name='thing'><link name='base'>"), "not a valid URDF");
}

TEST_F(UrdfMechanismTest, NoMovableJoint) {
  std::string urdf = Urdf("fixed", kDiagonal);
  ExpectUrdfError(Load(urdf), "has no movable joint, expected exactly one");
}

TEST_F(UrdfMechanismTest, TwoMovableJoints) {
  const std::string second =
      "<joint name='lid' type='revolute'><parent link='leaf'/><child link='lid'/><axis xyz='1 0 0'/>"
      "<limit lower='0' upper='1' effort='0' velocity='0'/></joint><link name='lid'/>";
  ExpectUrdfError(Load(Urdf("revolute", kDiagonal, second)),
                  "has 2 movable joints ('hinge', 'lid'), expected exactly one");
}

TEST_F(UrdfMechanismTest, MovingLinkWithoutInertial) {
  ExpectUrdfError(Load(Urdf("revolute", "")), "moving link 'leaf': needs an <inertial>");
}

TEST_F(UrdfMechanismTest, ImpossibleInertia) {
  ExpectUrdfError(Load(Urdf("revolute", "<inertial><mass value='2'/><inertia ixx='0.01' ixy='0' ixz='0' "
                                        "iyy='0.01' iyz='0' izz='0.1'/></inertial>")),
                  "violates the triangle inequality");
}

TEST_F(UrdfMechanismTest, LimitThatExcludesTheClosedPosition) {
  std::string urdf = Urdf("revolute", kDiagonal);
  urdf.replace(urdf.find("lower='0'"), 9, "lower='0.2'");
  ExpectUrdfError(Load(urdf), "must hold the closed position 0");
}

TEST(ParamsFileTest, RejectsAnUnknownFallback) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "ajar_bad_params_test.yaml").string();
  {
    std::ifstream in(SourcePath("worlds/params/default.yaml"));
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    text.replace(text.find("fallback: last_valid"), 20, "fallback: newest");
    std::ofstream(path) << text;
  }
  try {
    LoadParamsFile(path);
    ADD_FAILURE() << "accepted fallback: newest";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("field 'estimator.fallback'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'last_valid' or 'initial_axis'"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

// mobile.zone.shape: box (the shipped one), cylinder, capsule or platform; anything else, and a
// platform zone with a height_m (it follows the platform's shapes), names file, line, field,
// value and what was expected.
TEST(ParamsFileTest, ReadsTheZoneShapesAndNamesWhatIsWrong) {
  std::ifstream in(SourcePath("worlds/params/default.yaml"));
  const std::string shipped((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  using Shape = geometry::BaseZoneParams::Shape;
  ASSERT_TRUE(LoadParamsFromYaml(shipped, "shipped.yaml").mobile.has_value());
  EXPECT_EQ(LoadParamsFromYaml(shipped, "shipped.yaml").mobile->zone.shape, Shape::kBox);
  const std::string shape_line = "    shape: box ";
  ASSERT_NE(shipped.find(shape_line), std::string::npos);
  const auto with = [&](const std::string& shape, const std::string& height) {
    std::string text = shipped;
    text.replace(text.find(shape_line), shape_line.size(), "    shape: " + shape + " ");
    text.replace(text.find("    height_m: 0 "), 16, "    height_m: " + height + " ");
    return text;
  };
  const auto line_of = [](const std::string& text, const std::string& what) {
    return 1 + static_cast<int>(
                   std::count(text.begin(), text.begin() + static_cast<long>(text.find(what)), '\n'));
  };
  EXPECT_EQ(LoadParamsFromYaml(with("cylinder", "0"), "p.yaml").mobile->zone.shape, Shape::kCylinder);
  const ParameterFile capsule = LoadParamsFromYaml(with("capsule", "0.7"), "p.yaml");
  EXPECT_EQ(capsule.mobile->zone.shape, Shape::kCapsule);
  EXPECT_DOUBLE_EQ(capsule.mobile->zone.height_m, 0.7);
  const ParameterFile own = LoadParamsFromYaml(with("platform", "0"), "p.yaml");
  EXPECT_EQ(own.mobile->zone.shape, Shape::kPlatform);
  EXPECT_DOUBLE_EQ(own.mobile->zone.margin_m, 0.1);

  const std::string sphere = with("sphere", "0");
  try {
    LoadParamsFromYaml(sphere, "bad.yaml");
    ADD_FAILURE() << "accepted shape: sphere";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), "bad.yaml");
    EXPECT_EQ(e.line(), line_of(sphere, "shape: sphere"));
    EXPECT_EQ(e.field(), "mobile.zone.shape");
    EXPECT_EQ(e.value(), "sphere");
    EXPECT_EQ(e.expected(), "'box', 'cylinder', 'capsule' or 'platform'");
  }
  const std::string high = with("platform", "0.5");
  try {
    LoadParamsFromYaml(high, "bad.yaml");
    ADD_FAILURE() << "accepted a platform zone with height_m 0.5";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), "bad.yaml");
    EXPECT_EQ(e.line(), line_of(high, "height_m: 0.5"));
    EXPECT_EQ(e.field(), "mobile.zone.height_m");
    EXPECT_EQ(e.value(), "0.5");
    EXPECT_EQ(e.expected(), "0 with shape platform (that zone follows the platform's shapes)");
  }
}

// ajar's additions to the paper's laws are optional: absent, the paper's law (both false); the
// shipped file turns them on; anything but true or false names its field.
TEST(ParamsFileTest, AjarsAdditionsAreOffWhenAbsentAndTrueOrFalse) {
  std::ifstream in(SourcePath("worlds/params/default.yaml"));
  const std::string shipped((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const ParameterFile on = LoadParamsFromYaml(shipped, "shipped.yaml");
  EXPECT_TRUE(on.joint.measured_torque);
  EXPECT_TRUE(on.estimator.lag_compensation);
  EXPECT_TRUE(on.estimator.reversal_guard);
  ASSERT_TRUE(on.mobile.has_value());
  EXPECT_TRUE(on.mobile->measured_force);
  EXPECT_DOUBLE_EQ(on.joint.k_cor_per_s, 200);
  const auto without = [&shipped](const std::string& key) {
    std::string text = shipped;
    const auto at = text.find("  " + key + ":");
    EXPECT_NE(at, std::string::npos) << key;
    text.erase(at, text.find('\n', at) - at + 1);
    return text;
  };
  std::string paper = without("lag_compensation");
  const ParameterFile off = LoadParamsFromYaml(without("measured_torque"), "paper.yaml");
  EXPECT_FALSE(off.joint.measured_torque);
  EXPECT_FALSE(LoadParamsFromYaml(paper, "paper.yaml").estimator.lag_compensation);
  EXPECT_FALSE(LoadParamsFromYaml(without("reversal_guard"), "paper.yaml").estimator.reversal_guard);
  EXPECT_FALSE(LoadParamsFromYaml(without("measured_force"), "paper.yaml").mobile->measured_force);
  for (const std::string key : {"reversal_guard", "measured_force"}) {
    std::string wrong = shipped;
    wrong.replace(wrong.find(key + ": true"), key.size() + 6, key + ": 1");
    try {
      LoadParamsFromYaml(wrong, "bad.yaml");
      ADD_FAILURE() << "accepted " << key << ": 1";
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.value(), "1") << e.what();
      EXPECT_NE(e.field().find(key), std::string::npos) << e.what();
    }
  }
  std::string bad = shipped;
  bad.replace(bad.find("measured_torque: true"), 21, "measured_torque: yes");
  try {
    LoadParamsFromYaml(bad, "bad.yaml");
    ADD_FAILURE() << "accepted measured_torque: yes";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "joint.measured_torque") << e.what();
    EXPECT_EQ(e.value(), "yes") << e.what();
  }
}

// joint.forearm_clearance (ajar's addition) is an optional section: absent, off; given, all of its
// fields, each named when wrong or missing.
TEST(ParamsFileTest, TheForearmClearanceIsAnOptionalSectionWithAllItsFields) {
  std::ifstream in(SourcePath("worlds/params/default.yaml"));
  const std::string shipped((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const ParameterFile on = LoadParamsFromYaml(shipped, "shipped.yaml");
  EXPECT_DOUBLE_EQ(on.joint.clearance_gain_per_s, 10);
  EXPECT_DOUBLE_EQ(on.joint.clearance_free_angle_rad, 45 * M_PI / 180);
  EXPECT_DOUBLE_EQ(on.joint.clearance_turn_radius_m, 0.5);
  const auto at = shipped.find("  forearm_clearance:");
  ASSERT_NE(at, std::string::npos);
  const auto end = shipped.find("free_angle_deg: 45", at);
  ASSERT_NE(end, std::string::npos);
  const auto last = shipped.find("turn_radius_m: 0.5", at);
  ASSERT_NE(last, std::string::npos);
  std::string off = shipped;
  off.erase(at, shipped.find('\n', last) - at + 1);
  EXPECT_EQ(LoadParamsFromYaml(off, "paper.yaml").joint.clearance_gain_per_s, 0);

  std::string no_angle = shipped;
  no_angle.erase(end, shipped.find('\n', end) - end);
  try {
    LoadParamsFromYaml(no_angle, "bad.yaml");
    ADD_FAILURE() << "accepted a forearm_clearance without its free angle";
  } catch (const ConfigError& e) {
    EXPECT_NE(e.field().find("joint.forearm_clearance.free_angle"), std::string::npos) << e.what();
  }
  std::string negative = shipped;
  negative.replace(negative.find("gain_per_s: 10"), 14, "gain_per_s: -1");
  try {
    LoadParamsFromYaml(negative, "bad.yaml");
    ADD_FAILURE() << "accepted a negative clearance gain";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "joint.forearm_clearance.gain_per_s") << e.what();
    EXPECT_EQ(e.value(), "-1") << e.what();
  }
}

// The reader's errors carry their parts, not only the sentence.
TEST_F(BadWorldTest, TheErrorNamesFileLineFieldValueAndExpectation) {
  const std::string from = "    mass_kg: 3.0\n    damping_Nms", to = "    mass_kg: -3.0\n    damping_Nms";
  LoadWith(from, to);
  try {
    LoadWorldFile(path_);
    ADD_FAILURE() << "accepted mass_kg: -3.0";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), path_);
    EXPECT_EQ(e.line(), LineOf("-3.0"));
    EXPECT_EQ(e.field(), "mechanisms[0].mass_kg");
    EXPECT_EQ(e.value(), "-3.0");
    EXPECT_EQ(e.expected(), "in [0.001, 1000]");
    EXPECT_EQ(e.message(), "field 'mechanisms[0].mass_kg': value -3.0 is out of range, expected in [0.001, 1000]");
  }
}

// A URDF the reader cannot use is a ConfigError too (one type to catch), naming the world file's
// line and field and the URDF's own complaint.
TEST_F(BadWorldTest, AModelErrorIsAConfigError) {
  const std::string msg = LoadWith("model: lwr4", "urdf: robots/lwr4.urdf\n  base_link: lwr_base\n"
                                   "  ee_link: no_such_link\n  actuation: torque", sim::testing::KitchenWorldPath());
  EXPECT_NE(msg.find("field 'robot.urdf'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("no_such_link"), std::string::npos) << msg;
  static_assert(std::is_base_of_v<ConfigError, geometry::ModelError>);
}

// Each field of the mobile admittance is in its range; together, at the world's time step, they
// are not: the explicit integration of eq. (3) is stable only for h D_r < 2 M_r (admittance.h),
// and M_r = 0.0005, D_r = 2 need h < 0.0005 s, at 0.001 s. Only the struct's validator
// (ValidateMobileParams, at the control period) sees it, and the load fails at the parameter
// file's line of `admittance`, never first in an episode.
TEST(ParamsFileTest, ACombinationOnlyTheValidatorRejectsFailsAtLoadNamingFileAndLine) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "ajar_unstable_admittance_test";
  std::filesystem::create_directories(dir);
  const std::string params = (dir / "params.yaml").string();
  std::string text;
  {
    std::ifstream in(SourcePath("worlds/params/default.yaml"));
    text.assign((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    text.replace(text.find("rot_inertia_kgm2: 0.05"), 22, "rot_inertia_kgm2: 0.0005");
    std::ofstream(params) << text;
  }
  const int admittance_line =
      1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(text.find("  admittance:")), '\n'));
  // Alone the file is fine: no time step to integrate at.
  EXPECT_DOUBLE_EQ(LoadParamsFile(params).mobile->admittance.rot_inertia_kgm2, 0.0005);
  EXPECT_NO_THROW(LoadParamsFile(params, 0.0004));
  try {
    LoadWorldFile(sim::testing::MobileWorldPath(), params);
    ADD_FAILURE() << "the mobile world accepted an admittance unstable at its time step";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), params);
    EXPECT_EQ(e.line(), admittance_line);
    EXPECT_EQ(e.field(), "mobile.admittance");
    EXPECT_EQ(e.value(), "a control period of 0.001 s");
    EXPECT_EQ(e.expected(), "a period below 0.0005 s");
    EXPECT_NE(std::string(e.what()).find(params + ":" + std::to_string(admittance_line) +
                                         ": field 'mobile.admittance': "),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("unstable"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

TEST_F(BadWorldTest, MobilePlatformOffTheFloor) {
  const std::string msg = LoadWith("base_pose: {xyz_m: [-0.10, -0.35, 0]", "base_pose: {xyz_m: [-0.10, -0.35, 0.2]",
                                   sim::testing::MobileWorldPath());
  ExpectMessage(msg, path_, LineOf("base_pose:"), "robot.base_pose", "stands on the floor");
}

TEST_F(BadWorldTest, MobileBaseMissing) {
  const std::string msg = LoadWith("  mobile_base:\n    max_speed_m_per_s: 0.3\n", "  drive:\n    max_speed_m_per_s: 0.3\n",
                                   sim::testing::MobileWorldPath());
  ExpectMessage(msg, path_, LineOf("model: ur5_mobile"), "robot.mobile_base", "missing");
}

TEST_F(BadWorldTest, ServoOnATorqueControlledArm) {
  const std::string msg = LoadWith("  actuation: torque\n", "  actuation: torque\n  servo: {bandwidth_hz: 10}\n");
  ExpectMessage(msg, path_, LineOf("servo:"), "robot.servo", "no joint servo");
}

TEST_F(BadWorldTest, UnknownActuation) {
  const std::string msg = LoadWith("  actuation: torque\n", "  actuation: hydraulic\n");
  ExpectMessage(msg, path_, LineOf("hydraulic"), "robot.actuation", "expected 'torque' or 'velocity'");
}

TEST_F(BadWorldTest, ServoBandwidthTooHighForTheTimeStep) {
  const std::string msg = LoadWith("bandwidth_hz: 15 ", "bandwidth_hz: 500 ", sim::testing::MobileWorldPath());
  ExpectMessage(msg, path_, LineOf("bandwidth_hz"), "robot.servo.bandwidth_hz", "out of range");
}

}  // namespace
}  // namespace ajar::config
