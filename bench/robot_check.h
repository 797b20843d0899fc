#pragma once
// `ajar robot check`: can this robot be used, and how? What a user runs first on an arm of their
// own, before any episode.
//
//   ajar robot check [--world FILE]                   the world's robot (default: the kitchen's)
//   ajar robot check ROBOT.urdf --base-link B --ee-link E [--srdf FILE] [--params FILE]
//                    [--time-step S] [--tool NAME_OR_URDF [--tool-grasp-link G] [--mount-link M]]
//
// Prints the chain (base to end-effector, the URDF links merged into each moving link), each
// joint's type, limits, speed and effort, its smallest inertia 1/(M^-1)_ii and the joint
// impedance's stiffness bound at the time step (law_params.h's ImpedanceStiffness: margin = bound /
// the parameter file's stiffness; below 1 the layer bounds that joint), the mass of the arm and of
// what its last link carries, the self-collision filter's pairs with their reasons
// (geometry/self_collision.h) and the pairs it checks, and the reach (ArmReachBound). The world
// form reads the world file as an episode does, so every check of the world's reader (home clear
// of self-collision, the SRDF's links) runs too.
// Exit 0: usable (a bounded stiffness is reported, not an error). Exit 1 with the reason: a URDF,
// SRDF, world or parameter file that cannot be used. Exit 2: a bad command line.
#include <CLI/CLI.hpp>

#include <string>

namespace ajar::bench {

class RobotCheckCommand {
 public:
  /// Adds `robot check` to `app` (which must outlive this object).
  explicit RobotCheckCommand(CLI::App* app);
  RobotCheckCommand(const RobotCheckCommand&) = delete;
  RobotCheckCommand& operator=(const RobotCheckCommand&) = delete;

  bool parsed() const { return check_->parsed(); }
  /// Runs the parsed command; returns the exit code. Throws ConfigError (geometry::ModelError)
  /// for an input that cannot be used.
  int Run() const;

 private:
  CLI::App* check_ = nullptr;
  std::string world_path_;
  std::string urdf_path_;
  std::string base_link_;
  std::string ee_link_;
  std::string srdf_path_;
  std::string tool_;             // a shipped tool's name or a tool's URDF
  std::string tool_grasp_link_;  // with a tool's URDF
  std::string mount_link_;       // default: the end-effector link
  std::string params_path_;
  double time_step_s_ = 0.001;
};

}  // namespace ajar::bench
