#include "ajar/robot/start_grasp.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ajar::robot {


geometry::IkTarget StartGraspTarget(const RobotSpec& robot, const Eigen::Vector3d& p_WH) {
  geometry::IkTarget target;
  target.p_WE = p_WH;
  Eigen::Vector3d away = p_WH - robot.X_WB.translation();
  away.z() = 0;
  if (away.norm() > 1e-6) target.direction_W = away.normalized();
  target.axis_E = Eigen::Vector3d::UnitZ();
  return target;
}

geometry::IkOptions StartGraspIkOptions() {
  geometry::IkOptions ik;
  ik.max_iterations = 500;
  ik.position_tolerance_m = 1e-5;
  ik.direction_tolerance_rad = 1e-3;
  ik.damping = 0.05;
  ik.limit_margin_rad = kStartGraspLimitMargin_rad;
  ik.posture_gain = 0.1;
  return ik;
}

controller::VectorJ StartGraspSeed(const geometry::KinematicChain& chain, const RobotSpec& robot,
                                   const Eigen::Vector3d& p_WH) {
  const int n = chain.num_joints();
  if (static_cast<int>(robot.seed_posture_rad.size()) != n)
    throw std::invalid_argument("StartGraspSeed: expected " + std::to_string(n) +
                                " seed angles, got " +
                                std::to_string(robot.seed_posture_rad.size()));
  controller::VectorJ seed(n);
  for (int i = 0; i < n; ++i) seed[i] = robot.seed_posture_rad[i];
  const geometry::ChainJoint& first = chain.joints()[0];
  if (first.type == geometry::JointType::kRevolute) {
    const Eigen::Vector3d p_BH = robot.X_WB.inverse() * p_WH;
    const Eigen::Vector3d axis_B = first.X_PJ.linear() * first.axis_J;
    if (axis_B.isApprox(Eigen::Vector3d::UnitZ()) && p_BH.head<2>().norm() > 1e-6) {
      const double azimuth = std::atan2(p_BH.y(), p_BH.x());
      seed[0] = std::clamp(seed[0] + azimuth, first.lower, first.upper);
    }
  }
  return seed;
}

std::optional<geometry::IkResult> SolveStartGrasp(const geometry::KinematicChain& chain,
                                                  const RobotSpec& robot,
                                                  const Eigen::Vector3d& p_WH,
                                                  const controller::VectorJ& seed) {
  return geometry::SolveIk(chain, robot.X_WB, StartGraspTarget(robot, p_WH), seed,
                           StartGraspIkOptions());
}

}  // namespace ajar::robot
