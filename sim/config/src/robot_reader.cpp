// Reading a world file's robot (`robot:`, worlds/README.md): a shipped model or a URDF, its
// platform and servo, where it stands, checked against its own joints.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>

#include "ajar/config/data_dir.h"
#include "ajar/config/world_file.h"
#include "ajar/geometry/platform.h"
#include "ajar/geometry/self_collision.h"
#include "ajar/robot/robot_model.h"
#include "readers.h"

namespace ajar::config::internal {

using robot::Actuation;
using robot::MobileBaseSpec;
using robot::RobotSpec;

namespace {

namespace fs = std::filesystem;

// Robots shipped in worlds/robots, by name.
struct ShippedRobot {
  const char* name;
  const char* urdf;
  const char* base_link;
  const char* ee_link;
  Actuation actuation;
  const char* ft_sensor_link;  // "" for none
  const char* platform_link;   // "" for a stationary arm
  // Where a tool goes (robot.tool): the flange's link, and the flange face's offset along that
  // link's z axis. A tool takes the place of the hand the model carries below it.
  const char* flange_link;
  double flange_z_m;
};
constexpr ShippedRobot kShippedRobots[] = {
    {"lwr4", "lwr4.urdf", "lwr_base", "lwr_ee", Actuation::kTorque, "", "", "lwr_link7", 0.078},
    {"panda", "panda.urdf", "panda_link0", "panda_grasp", Actuation::kTorque, "", "",
     "panda_link8", 0},
    {"ur5_mobile", "ur5_mobile.urdf", "base_link", "grasp_point", Actuation::kVelocity, "ft_sensor",
     "mobile_base", "ft_sensor", 0},
};

// `robot.tool`: a shipped tool's name, or a map with `model` or `urdf` (and `grasp_link`), and
// where it goes, `mount_link` and `mount_pose` (by default the shipped arm's flange, or a URDF
// robot's ee_link).
robot::ToolSpec ReadTool(YamlValue value, const RobotSpec& robot, const ShippedRobot* shipped,
                         const std::string& world_path) {
  robot::ToolSpec tool;
  const auto shipped_tool = [&](const YamlValue& name_value, const std::string& name) {
    const std::optional<robot::ToolSpec> found = ShippedTool(name);
    if (!found) {
      const std::string known = ShippedToolNames();
      name_value.Fail(ConfigProblem{"", name, "one of " + known,
                                    "unknown tool '" + name + "', expected one of " + known +
                                        " (or give 'urdf' and 'grasp_link')"});
    }
    tool.model = found->model;
    tool.mount.urdf_path = found->mount.urdf_path;
    tool.mount.grasp_link = found->mount.grasp_link;
  };
  tool.mount_link = shipped ? shipped->flange_link : robot.ee_link;
  if (shipped) tool.mount.X_MT.translation() = Eigen::Vector3d(0, 0, shipped->flange_z_m);
  if (value.IsScalar()) {
    shipped_tool(value, value.String());
    return tool;
  }
  YamlMap t = value.Map();
  if (t.Has("model") == t.Has("urdf"))
    t.Fail(ConfigProblem{"", "", "'model' or 'urdf'",
                         "give 'model' (a shipped tool) or 'urdf' with 'grasp_link', one of them"});
  if (t.Has("model")) {
    shipped_tool(t.Value("model"), t.String("model"));
  } else {
    tool.mount.urdf_path = ResolvePath(world_path, t.String("urdf"));
    tool.mount.grasp_link = t.String("grasp_link");
  }
  if (t.Has("mount_link")) {
    tool.mount_link = t.String("mount_link");
    tool.mount.X_MT = Eigen::Isometry3d::Identity();  // the flange's offset is the flange's only
    std::vector<std::string> links;
    try {
      links = geometry::UrdfLinkNames(robot.urdf_path);
    } catch (const geometry::ModelError&) {
      // the robot's URDF is unusable: CheckAgainstChain says why
    }
    if (!links.empty() && std::find(links.begin(), links.end(), tool.mount_link) == links.end())
      t.Fail(ConfigProblem{"mount_link", tool.mount_link, "a link of " + robot.urdf_path,
                           "link '" + tool.mount_link + "' is not in " + robot.urdf_path});
  }
  if (t.Has("mount_pose")) tool.mount.X_MT = t.Pose("mount_pose");
  t.Finish();
  return tool;
}

// The platform's drives and their limits (`mobile_base:`); X_WP from the robot's base_pose.
MobileBaseSpec ReadMobileBase(YamlMap b, const std::string& platform_link,
                              const Eigen::Isometry3d& X_WP) {
  MobileBaseSpec base;
  base.platform_link = platform_link;
  base.X_WP = X_WP;
  base.max_speed_m_per_s = b.Number("max_speed_m_per_s", 1e-3, 10);
  constexpr double kDegToRad = M_PI / 180.0;
  base.max_yaw_rate_rad_per_s = b.Number("max_yaw_rate_deg_per_s", 0.1, 600) * kDegToRad;
  base.max_accel_m_per_s2 = b.Number("max_accel_m_per_s2", 1e-3, 100);
  base.max_yaw_accel_rad_per_s2 = b.Number("max_yaw_accel_deg_per_s2", 0.1, 6000) * kDegToRad;
  base.max_force_N = b.Number("max_force_N", 1, 1e5);
  base.max_torque_Nm = b.Number("max_torque_Nm", 1, 1e5);
  b.Finish();
  b.Check(base.Validate());
  return base;
}

constexpr double kServoMaxTimeStep_s = 0.001;  // the servo's bandwidth bound assumes 1 kHz at most

// The seed posture and home against the robot's own joints, here where the file can be named.
// Checks the robot against its chain and computes its self-collision filter (with the SRDF's
// pairs), once per world file: every episode's checks use it. Home is a start state, so an
// unfiltered pair that overlaps there is the home's error, before any episode runs.
void CheckAgainstChain(YamlMap& r, RobotSpec* robot) {
  ConfigCheck problem;
  std::optional<geometry::KinematicChain> chain;
  try {
    chain = robot::ReadRobotChain(*robot);
    problem = robot::ValidateRobotForChain(*robot, *chain);
  } catch (const geometry::ModelError& e) {
    const bool tools = robot->tool && e.file() == robot->tool->mount.urdf_path;
    r.Fail(ConfigProblem{tools ? "tool" : robot->model.empty() ? "urdf" : "model", "",
                         e.expected(), e.what()});
  }
  r.Check(problem);
  std::vector<geometry::SrdfDisabledPair> srdf;
  if (!robot->srdf_path.empty()) {
    try {
      srdf = geometry::ReadSrdfDisabledCollisions(robot->srdf_path, robot::RobotLinkNames(*robot));
    } catch (const geometry::ModelError& e) {
      r.Fail(ConfigProblem{"srdf", "", "an SRDF whose <disable_collisions> name links of the URDF",
                           e.what()});
    }
  }
  const auto vector = [n = chain->num_joints()](const std::vector<double>& values) {
    controller::VectorJ q(n);
    for (int i = 0; i < n; ++i) q[i] = values[static_cast<std::size_t>(i)];
    return q;
  };
  std::vector<controller::VectorJ> postures{vector(robot->seed_posture_rad)};
  if (robot->home_rad) postures.push_back(vector(*robot->home_rad));
  robot->self_collision = std::make_shared<const geometry::SelfCollisionFilter>(
      geometry::SelfCollisionFilter::Compute(*chain, srdf, postures));
  if (robot->home_rad) {
    const controller::VectorJ q_home = vector(*robot->home_rad);
    if (const auto overlap = geometry::DeepestSelfOverlap(*chain, *robot->self_collision, q_home)) {
      r.Fail(ConfigProblem{r.Has("home_rad") ? "home_rad" : "home_deg", "",
                           "a home where no checked pair of links overlaps",
                           "the arm collides with itself at home: " +
                               geometry::Describe(*chain, *overlap) +
                               " (a pair no check may see is filtered by robot.srdf)"});
    }
  }
}

}  // namespace

bool OnTheFloor(const Eigen::Isometry3d& X_WP) {
  return std::abs(X_WP.translation().z()) <= 1e-9 &&
         (X_WP.linear().col(2) - Eigen::Vector3d::UnitZ()).norm() <= 1e-9;
}

const char* const kOnTheFloor = "z 0 and a rotation about z only";

const char* const kNotOnTheFloor =
    "a mobile robot's platform stands on the floor: expected z 0 and a rotation about z only "
    "(rpy_deg [0, 0, yaw])";

RobotSpec ReadRobot(YamlMap r, const std::string& world_path) {
  RobotSpec robot;
  std::string platform_link;
  const ShippedRobot* shipped_robot = nullptr;
  if (r.Has("model")) {
    robot.model = r.String("model");
    for (const char* key :
         {"urdf", "base_link", "ee_link", "actuation", "ft_sensor_link", "platform_link"})
      if (r.Has(key))
        r.Fail(ConfigProblem{key, "", "'model' or 'urdf', not both",
                             "give 'model' (a shipped robot) or 'urdf' with 'base_link' and "
                             "'ee_link', not both"});
    std::string known;
    for (const ShippedRobot& shipped : kShippedRobots) {
      known += (known.empty() ? "'" : ", '") + std::string(shipped.name) + "'";
      if (robot.model != shipped.name) continue;
      shipped_robot = &shipped;
      robot.urdf_path = (fs::path(DataDir()) / "robots" / shipped.urdf).lexically_normal().string();
      robot.base_link = shipped.base_link;
      robot.ee_link = shipped.ee_link;
      robot.actuation = shipped.actuation;
      robot.ft_sensor_link = shipped.ft_sensor_link;
      platform_link = shipped.platform_link;
    }
    if (robot.urdf_path.empty())
      r.Fail(ConfigProblem{"model", "", "one of " + known,
                           "unknown robot model '" + robot.model + "', expected one of " + known +
                               " (or give 'urdf', 'base_link' and 'ee_link')"});
  } else {
    robot.urdf_path = ResolvePath(world_path, r.String("urdf"));
    robot.base_link = r.String("base_link");
    robot.ee_link = r.String("ee_link");
    const std::string actuation = r.String("actuation");
    if (actuation == "torque") robot.actuation = Actuation::kTorque;
    else if (actuation == "velocity") robot.actuation = Actuation::kVelocity;
    else r.Fail(ConfigProblem{"actuation", "", "'torque' or 'velocity'",
                              "expected 'torque' or 'velocity', got '" + actuation + "'"});
    if (r.Has("ft_sensor_link")) robot.ft_sensor_link = r.String("ft_sensor_link");
    if (r.Has("platform_link")) platform_link = r.String("platform_link");
  }
  const Eigen::Isometry3d X_W_root = r.Pose("base_pose");
  robot.X_WB = X_W_root;
  if (!platform_link.empty()) {
    if (!OnTheFloor(X_W_root)) r.Fail(ConfigProblem{"base_pose", "", kOnTheFloor, kNotOnTheFloor});
    geometry::PlatformModel platform;
    try {
      platform = geometry::ReadPlatform(robot.urdf_path, platform_link, robot.base_link);
    } catch (const geometry::ModelError& e) {
      r.Fail(ConfigProblem{robot.model.empty() ? "urdf" : "model", "", e.expected(), e.what()});
    }
    robot.mobile_base = ReadMobileBase(r.Map("mobile_base"), platform_link, X_W_root);
    robot.mobile_base->X_PA = platform.X_PA;
    robot.X_WB = X_W_root * platform.X_PA;
  } else if (r.Has("mobile_base")) {
    r.Fail(ConfigProblem{"mobile_base", "", "no mobile_base for a robot without a platform",
                         "this robot has no platform (give 'platform_link' with a URDF robot)"});
  }
  if (robot.actuation == Actuation::kVelocity) {
    YamlMap s = r.Map("servo");
    // Explicit integration of the servo is stable for w dt well under 1.
    robot.servo.bandwidth_hz =
        s.Number("bandwidth_hz", 0.1, 0.1 / (2 * M_PI * kServoMaxTimeStep_s));
    robot.servo.damping_ratio = s.Number("damping_ratio", 1e-3, 10);
    robot.servo.max_tracking_error_rad = s.Angle("max_tracking_error", 1e-6, 1);
    s.Finish();
    s.Check(robot.servo.Validate());
  } else if (r.Has("servo")) {
    r.Fail(ConfigProblem{"servo", "", "no servo for a torque-controlled robot",
                         "a torque-controlled robot has no joint servo: remove it"});
  }
  robot.seed_posture_rad = r.Angles("seed_posture");
  if (r.Has("home_deg") || r.Has("home_rad") || r.Has("home")) robot.home_rad = r.Angles("home");
  if (r.Has("grasp_max_force_N"))
    robot.grasp_max_force_N = r.Number("grasp_max_force_N", 1e-3, 1e6);
  if (r.Has("srdf")) robot.srdf_path = ResolvePath(world_path, r.String("srdf"));
  if (r.Has("tool")) robot.tool = ReadTool(r.Value("tool"), robot, shipped_robot, world_path);
  CheckAgainstChain(r, &robot);
  r.Finish();
  return robot;
}

}  // namespace ajar::config::internal
