#include "robot_check.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ajar/config/world_file.h"
#include "ajar/geometry/base_placement.h"
#include "ajar/geometry/kinematic_chain.h"
#include "ajar/geometry/self_collision.h"
#include "ajar/robot/law_params.h"
#include "ajar/robot/robot_model.h"
#include "cli_conventions.h"

namespace ajar::bench {
namespace {

constexpr double kDeg = 180.0 / M_PI;

// Everything the report needs, from either form of the command.
struct CheckedRobot {
  std::string urdf_path, base_link, ee_link, srdf_path;
  std::optional<robot::ToolSpec> tool;
  geometry::KinematicChain chain;
  std::shared_ptr<const geometry::SelfCollisionFilter> filter;
  robot::ImpedanceParams impedance;
  double time_step_s = 0;
  bool torque_controlled = true;
};

void PrintJoints(const CheckedRobot& r) {
  const geometry::KinematicChain& chain = r.chain;
  const robot::ImpedanceStiffness stiffness =
      robot::ImpedanceStiffnessOf(r.impedance, chain, r.time_step_s);
  std::printf("joints (the impedance's stiffness bound at %.4g s, %g N m/rad asked for%s):\n",
              r.time_step_s, r.impedance.stiffness_Nm_per_rad,
              r.torque_controlled ? "" : "; a velocity-controlled arm's servo is model-based");
  std::printf("  %-20s %-9s %19s %11s %9s %13s %14s %7s\n", "joint", "type", "limits",
              "speed", "effort", "inertia", "K bound", "margin");
  for (int i = 0; i < chain.num_joints(); ++i) {
    const geometry::ChainJoint& j = chain.joints()[static_cast<std::size_t>(i)];
    const bool revolute = j.type == geometry::JointType::kRevolute;
    const double scale = revolute ? kDeg : 1.0;
    std::printf("  %-20s %-9s %8.1f..%-6.1f %-3s %7.1f/s %7.1f %s %9.2e %s %10.4g %s %7.2f%s\n",
                j.name.c_str(), revolute ? "revolute" : "prismatic", j.lower * scale,
                j.upper * scale, revolute ? "deg" : "m", j.velocity_limit * scale,
                j.effort_limit, revolute ? "N m" : "N  ", stiffness.min_inertia_kg_m2[i],
                revolute ? "kg m2" : "kg   ", stiffness.limit_Nm_per_rad[i],
                revolute ? "N m/rad" : "N/m    ",
                stiffness.limit_Nm_per_rad[i] / stiffness.requested_Nm_per_rad[i],
                stiffness.applied_Nm_per_rad[i] < stiffness.requested_Nm_per_rad[i] ? "  bounded"
                                                                                      : "");
  }
  if (r.torque_controlled && stiffness.bounded())
    std::printf("note: %s\n", stiffness.Describe(chain, r.time_step_s).c_str());
}

void PrintLinks(const CheckedRobot& r) {
  const geometry::KinematicChain& chain = r.chain;
  double mass_kg = 0;
  std::printf("links (moving bodies; the URDF links fixed to each are merged into it):\n");
  std::map<int, std::string> merged;
  for (const geometry::MergedLink& m : chain.merged_links()) {
    if (m.name == chain.links()[static_cast<std::size_t>(m.link_index)].name) continue;
    merged[m.link_index] += (merged[m.link_index].empty() ? "" : ", ") + m.name;
  }
  for (std::size_t k = 0; k < chain.links().size(); ++k) {
    const geometry::ChainLink& link = chain.links()[k];
    if (k > 0) mass_kg += link.inertial.mass_kg;
    const int index = static_cast<int>(k);
    std::printf("  %-20s %7.3f kg, %zu collision shape%s%s%s\n", link.name.c_str(),
                link.inertial.mass_kg, link.collisions.size(),
                link.collisions.size() == 1 ? "" : "s", merged.count(index) ? ", with " : "",
                merged.count(index) ? merged[index].c_str() : "");
  }
  std::printf("  moving mass %.3f kg (the last link carries %.3f kg)\n", mass_kg,
              chain.links().back().inertial.mass_kg);
}

void PrintSelfCollision(const CheckedRobot& r) {
  const geometry::KinematicChain& chain = r.chain;
  const geometry::SelfCollisionFilter& filter = *r.filter;
  std::map<geometry::SelfPairReason, int> count;
  for (const geometry::FilteredPair& p : filter.filtered()) ++count[p.reason];
  const auto checked = filter.CheckedPairs(chain);
  std::printf("self-collision (%s): %zu pairs checked; filtered: %d adjacent, %d default, %d "
              "always, %d srdf\n",
              r.srdf_path.empty() ? "no SRDF" : r.srdf_path.c_str(), checked.size(),
              count[geometry::SelfPairReason::kAdjacent], count[geometry::SelfPairReason::kDefault],
              count[geometry::SelfPairReason::kAlways], count[geometry::SelfPairReason::kSrdf]);
  for (const geometry::FilteredPair& p : filter.filtered()) {
    if (p.reason == geometry::SelfPairReason::kAdjacent) continue;
    std::printf("  filtered %s ~ %s: %s%s%s%s\n",
                chain.links()[static_cast<std::size_t>(p.link_a)].name.c_str(),
                chain.links()[static_cast<std::size_t>(p.link_b)].name.c_str(), ToString(p.reason),
                p.detail.empty() ? "" : " (", p.detail.c_str(), p.detail.empty() ? "" : ")");
  }
}

}  // namespace

RobotCheckCommand::RobotCheckCommand(CLI::App* app) : world_path_(AJAR_DEFAULT_WORLD) {
  CLI::App* robot = app->add_subcommand("robot", "The robot's own description: `robot check`");
  robot->require_subcommand(1);
  check_ = robot->add_subcommand(
      "check", "Whether a robot can be used: its chain, limits, self-collision pairs, the joint "
               "impedance's stability bounds and reach; exit 1 with the reason if it cannot");
  check_->add_option("urdf", urdf_path_, "A robot's URDF (instead of a world's robot)")
      ->check(CLI::ExistingFile);
  CLI::Option* world =
      check_->add_option("--world", world_path_, "World file whose robot is checked (default: "
                                                 "the kitchen)")
          ->check(CLI::ExistingFile);
  CLI::Option* base = check_->add_option("--base-link", base_link_, "With a URDF: the chain's base link");
  CLI::Option* ee =
      check_->add_option("--ee-link", ee_link_, "With a URDF: the end-effector link (the grasp point)");
  check_->add_option("--srdf", srdf_path_, "With a URDF: its SRDF (MoveIt's disable_collisions)")
      ->check(CLI::ExistingFile);
  CLI::Option* tool = check_->add_option(
      "--tool", tool_,
      "With a URDF: a tool on it (robot.tool, worlds/README.md): a shipped tool's name "
      "(parallel_jaw) or a tool's URDF, in place of the links fixed below its mount");
  check_->add_option("--tool-grasp-link", tool_grasp_link_,
                     "With a tool's URDF: its link whose frame is the grasp point")
      ->needs(tool);
  check_->add_option("--mount-link", mount_link_,
                     "With --tool: the robot's link the tool is fixed to (default: --ee-link)")
      ->needs(tool);
  check_->add_option("--params", params_path_,
                     "With a URDF: the parameter file whose impedance is checked (default: the "
                     "shipped worlds/params/default.yaml)")
      ->check(CLI::ExistingFile);
  check_->add_option("--time-step", time_step_s_, "With a URDF: the world's time step, s")
      ->check(CLI::Range(1e-5, 0.1));
  tool->needs("urdf");
  world->excludes("urdf");
  base->needs("urdf");
  ee->needs("urdf");
}

int RobotCheckCommand::Run() const {
  CheckedRobot r;
  if (urdf_path_.empty()) {
    const config::WorldSpec world = config::LoadWorldFile(world_path_);
    r.urdf_path = world.robot.urdf_path;
    r.base_link = world.robot.base_link;
    r.ee_link = world.robot.ee_link;
    r.srdf_path = world.robot.srdf_path;
    r.tool = world.robot.tool;
    r.chain = robot::LoadRobotChain(world.robot);
    r.filter = world.robot.self_collision;
    r.impedance = world.params.impedance;
    r.time_step_s = world.time_step_s;
    r.torque_controlled = world.robot.actuation == robot::Actuation::kTorque;
    std::printf("robot of %s\n", world_path_.c_str());
  } else {
    if (base_link_.empty() || ee_link_.empty()) {
      std::fprintf(stderr, "ajar robot check: a URDF needs --base-link and --ee-link\n");
      return kExitUsage;
    }
    r.urdf_path = urdf_path_;
    r.base_link = base_link_;
    r.ee_link = ee_link_;
    r.srdf_path = srdf_path_;
    if (!tool_.empty()) {
      r.tool = config::ShippedTool(tool_);
      if (!r.tool) {
        if (tool_grasp_link_.empty()) {
          std::fprintf(stderr,
                       "ajar robot check: --tool '%s' is not a shipped tool (%s); a tool's URDF "
                       "needs --tool-grasp-link\n",
                       tool_.c_str(), config::ShippedToolNames().c_str());
          return kExitUsage;
        }
        r.tool = robot::ToolSpec{};
        r.tool->mount.urdf_path = tool_;
        r.tool->mount.grasp_link = tool_grasp_link_;
      }
      r.tool->mount_link = mount_link_.empty() ? ee_link_ : mount_link_;
    }
    // The robot as a world file would describe it: its chain and links as the world's reader
    // takes them.
    robot::RobotSpec spec;
    spec.urdf_path = urdf_path_;
    spec.base_link = base_link_;
    spec.ee_link = ee_link_;
    spec.tool = r.tool;
    r.chain = robot::ReadRobotChain(spec);
    std::vector<geometry::SrdfDisabledPair> srdf;
    if (!srdf_path_.empty())
      srdf = geometry::ReadSrdfDisabledCollisions(srdf_path_, robot::RobotLinkNames(spec));
    r.filter = std::make_shared<const geometry::SelfCollisionFilter>(
        geometry::SelfCollisionFilter::Compute(r.chain, srdf));
    const std::string params =
        params_path_.empty() ? std::string(AJAR_DEFAULT_PARAMS) : params_path_;
    r.impedance = config::LoadParamsFile(params).impedance;
    r.time_step_s = time_step_s_;
  }
  std::printf("%s: %s -> %s, %d joints\n", r.urdf_path.c_str(), r.base_link.c_str(),
              r.ee_link.c_str(), r.chain.num_joints());
  if (r.tool) {
    std::printf("tool: %s on %s, its grasp link %s the end-effector (in place of the links the "
                "URDF fixes below %s)\n",
                r.tool->model.empty() ? r.tool->mount.urdf_path.c_str() : r.tool->model.c_str(),
                r.tool->mount_link.c_str(), r.tool->mount.grasp_link.c_str(),
                r.tool->mount_link.c_str());
  }
  PrintLinks(r);
  PrintJoints(r);
  PrintSelfCollision(r);
  std::printf("reach: at most %.3f m from the first joint\n", geometry::ArmReachBound(r.chain));
  std::printf("usable: yes\n");
  return 0;
}

}  // namespace ajar::bench
