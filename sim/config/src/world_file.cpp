// Reading world files (worlds/*.yaml, worlds/README.md): the world's own fields and scene here,
// its robot, mechanisms and parameter file by their readers (readers.h).
#include "ajar/config/world_file.h"

#include <filesystem>

#include "ajar/config/data_dir.h"
#include "readers.h"

namespace ajar::config {

namespace fs = std::filesystem;
using robot::RobotSpec;

RobotSpec WorldSpec::RobotForTask(int index) const {
  RobotSpec r = robot;
  const std::optional<Eigen::Isometry3d>& pose =
      mechanisms.at(static_cast<std::size_t>(index)).robot_base_pose;
  if (!pose) return r;
  if (r.mobile_base) {
    r.mobile_base->X_WP = *pose;
    r.X_WB = *pose * r.mobile_base->X_PA;
  } else {
    r.X_WB = *pose;
  }
  return r;
}

std::optional<int> WorldSpec::FindMechanism(const std::string& name) const {
  for (std::size_t i = 0; i < mechanisms.size(); ++i)
    if (mechanisms[i].name == name) return static_cast<int>(i);
  return std::nullopt;
}

namespace {

// The furniture and mechanisms of `top` (a world file's, or its scene's) into `w`, whose robot is
// read: paths in them resolve against the file they stand in.
void ReadScene(YamlMap& top, WorldSpec* world) {
  WorldSpec& w = *world;
  if (top.Has("furniture")) {
    for (YamlMap f : top.List("furniture")) {
      FurnitureSpec s;
      s.name = f.String("name");
      s.shape = internal::ReadShapeFields(f, 100, false);
      s.X_WF = f.Pose("pose");
      s.unmodelled = f.Has("unmodelled") && f.Boolean("unmodelled");
      f.Finish();
      w.furniture.push_back(s);
    }
  }
  for (YamlMap m : top.List("mechanisms")) {
    MechanismSpec s = internal::ReadMechanism(m, &w.furniture);
    if (s.robot_base_pose && w.robot.mobile_base && !internal::OnTheFloor(*s.robot_base_pose))
      m.Fail(ConfigProblem{"task", "", internal::kOnTheFloor,
                           std::string("robot_base_pose: ") + internal::kNotOnTheFloor});
    if (w.FindMechanism(s.name))
      m.Fail(ConfigProblem{"name", "", "a name not used before",
                           "mechanism name '" + s.name + "' is used twice"});
    w.mechanisms.push_back(std::move(s));
  }
  if (w.mechanisms.empty())
    top.Fail(ConfigProblem{"mechanisms", "", "at least one mechanism",
                           "expected at least one mechanism"});
}

}  // namespace

WorldSpec LoadWorldFile(const std::string& path, const std::string& params_override_path) {
  YamlMap top(LoadYamlFile(path), path, "");
  WorldSpec w;
  w.path = path;
  w.gravity_W = top.Vector3("gravity_m_per_s2", -100, 100);
  w.time_step_s = top.Number("time_step_s", 1e-5, 0.01);
  if (top.Has("solver_iterations")) w.solver_iterations = top.Integer("solver_iterations", 1, 1000);
  w.params_path = params_override_path.empty() ? ResolvePath(path, top.String("params"))
                                               : params_override_path;
  if (!params_override_path.empty() && top.Has("params")) top.String("params");  // read: known
  w.robot = internal::ReadRobot(top.Map("robot"), path);
  if (top.Has("scene")) {
    // Another world file's furniture and mechanisms (its robot, parameters and the rest are not
    // read): one scene for several robots.
    if (top.Has("furniture") || top.Has("mechanisms"))
      top.Fail(ConfigProblem{"scene", "", "'scene' or 'furniture'/'mechanisms', not both",
                             "a world with a scene takes its furniture and mechanisms from it; "
                             "give either 'scene' or 'furniture'/'mechanisms'"});
    const std::string scene_path = ResolvePath(path, top.String("scene"));
    if (fs::weakly_canonical(scene_path) == fs::weakly_canonical(path))
      top.Fail(
          ConfigProblem{"scene", "", "another world file", "the world cannot be its own scene"});
    YamlMap scene(LoadYamlFile(scene_path), scene_path, "");
    if (scene.Has("scene"))
      top.Fail(ConfigProblem{"scene", "", "a world without a scene of its own",
                             "'" + scene_path + "' has a scene of its own; name that one instead"});
    ReadScene(scene, &w);
  } else {
    ReadScene(top, &w);
  }
  top.Finish();
  // Checked at the world's time step, which is the controllers' control period.
  w.params = LoadParamsFile(w.params_path, w.time_step_s);
  return w;
}

namespace {

// Tools shipped in worlds/robots/tools, by name: their URDF and grasp link.
struct ShippedToolFile {
  const char* name;
  const char* urdf;
  const char* grasp_link;
};
constexpr ShippedToolFile kShippedTools[] = {
    {"parallel_jaw", "parallel_jaw.urdf", "parallel_jaw_tcp"},
};

}  // namespace

std::optional<robot::ToolSpec> ShippedTool(const std::string& name) {
  for (const ShippedToolFile& t : kShippedTools) {
    if (name != t.name) continue;
    robot::ToolSpec tool;
    tool.model = name;
    tool.mount.urdf_path =
        (fs::path(DataDir()) / "robots" / "tools" / t.urdf).lexically_normal().string();
    tool.mount.grasp_link = t.grasp_link;
    return tool;
  }
  return std::nullopt;
}

std::string ShippedToolNames() {
  std::string known;
  for (const ShippedToolFile& t : kShippedTools)
    known += (known.empty() ? "'" : ", '") + std::string(t.name) + "'";
  return known;
}

}  // namespace ajar::config
