// Micro-benchmarks (Google Benchmark). Run: ./build/bench/ajar_benchmarks
// Figures to read: the control cycle (must stay under 3 us), the Bullet step of the LWR-and-door
// scene, the door episode's real-time factor (counter "real_time_factor", must be >= 50), and
// loading the kitchen world with its Bullet scene (must stay under 50 ms), the arm's FCL
// distance cycle against the kitchen's collision model, one approach-planning validity check with
// and without its bounding-box prefilter, and the approach plan to every kitchen mechanism from
// home (median must stay under 50 ms).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <limits>
#include <vector>

#include "ajar/config/world_file.h"
#include "ajar/controller/constraint_estimator.h"
#include "ajar/controller/joint_impedance.h"
#include "ajar/controller/joint_setpoint.h"
#include "ajar/geometry/approach_planner.h"
#include "ajar/geometry/arm_collision_checker.h"
#include "ajar/geometry/base_zone.h"
#include "ajar/geometry/collision_world.h"
#include "ajar/geometry/kinematic_chain.h"
#include "ajar/geometry/platform.h"
#include "ajar/physics/bullet_world.h"
#include "ajar/physics/reference_scene.h"
#include "ajar/robot/law_params.h"
#include "ajar/robot/mobile_robot_controller.h"
#include "ajar/robot/robot_model.h"
#include "ajar/robot/setpoint_robot_controller.h"
#include "ajar/robot/start_grasp.h"
#include "ajar/sim/approach.h"
#include "ajar/sim/episode.h"
#include "ajar/sim/world_model.h"
#ifdef AJAR_HAVE_MUJOCO
#include "mujoco_reference.h"
#endif

namespace {

using ajar::controller::VectorJ;

const ajar::config::WorldSpec& World() {
  static const ajar::config::WorldSpec world =
      ajar::config::LoadWorldFile(std::string(AJAR_SOURCE_DIR) + "/worlds/default.yaml");
  return world;
}

const ajar::geometry::KinematicChain& Chain() {
  static const ajar::geometry::KinematicChain chain = ajar::geometry::KinematicChain::FromUrdfFile(
      World().robot.urdf_path, World().robot.base_link, World().robot.ee_link);
  return chain;
}

const ajar::config::WorldSpec& Kitchen() {
  static const ajar::config::WorldSpec world =
      ajar::config::LoadWorldFile(std::string(AJAR_SOURCE_DIR) + "/worlds/kitchen.yaml");
  return world;
}

VectorJ SomePosture() {
  VectorJ q(7);
  q << 0.1, 0.7, -0.2, 1.2, 0.3, -0.4, 0.2;
  return q;
}

void BM_EstimatorUpdate(benchmark::State& state) {
  ajar::controller::ConstraintEstimator estimator(World().params.estimator);
  estimator.Reset(Eigen::Vector3d::UnitX());
  Eigen::Vector3d v(0.01, 0.02, -0.005);
  for (auto _ : state) {
    v.x() += 1e-9;
    benchmark::DoNotOptimize(estimator.Update(v));
  }
}
BENCHMARK(BM_EstimatorUpdate);

void BM_JointSetpointLaw(benchmark::State& state) {
  const auto& chain = Chain();
  ajar::geometry::KinematicsData data(chain);
  const VectorJ q = SomePosture();
  ajar::geometry::ForwardKinematics(chain, World().robot.X_WB, q, &data);
  ajar::controller::Jacobian6 J(6, 7);
  ajar::geometry::EndEffectorJacobian(chain, data, &J);
  VectorJ K(7);
  K.setConstant(World().params.impedance.stiffness_Nm_per_rad);
  const ajar::controller::JointSetpointController law(ajar::robot::JointLaw(World().params), K,
                                                      chain.limits());
  VectorJ q_d = q;
  q_d[1] += 0.01;
  const VectorJ tau_ext = K.cwiseProduct(q_d - q);  // as if at rest
  ajar::controller::SetpointCommand command;
  for (auto _ : state) {
    law.Compute(q, q_d, J, Eigen::Vector3d(-1, 0, 0), tau_ext, &command);
    benchmark::DoNotOptimize(command.u.data());
  }
}
BENCHMARK(BM_JointSetpointLaw);

// One whole control cycle of the robot: model (FK, J, g, M), estimator, set-point law, impedance.
void BM_ControlCycle(benchmark::State& state) {
  const auto kind = static_cast<ajar::robot::ControllerKind>(state.range(0));
  ajar::robot::SetpointRobotController controller(kind, World().params, Chain(), World().robot.X_WB,
                                                World().gravity_W, World().time_step_s);
  ajar::robot::RobotState robot;
  robot.q = SomePosture();
  robot.qdot = VectorJ::Constant(7, 0.01);
  robot.has_joint_torque = true;  // an LWR's joint torque sensors
  robot.tau_J_Nm = VectorJ::Constant(7, 1.0);
  controller.Start(robot, ajar::robot::TaskHint{});
  ajar::robot::RobotCommand command;
  for (auto _ : state) {
    robot.q[0] += 1e-7;
    controller.Update(robot, &command);
    benchmark::DoNotOptimize(command.q_d_rad.data());
  }
  state.SetLabel(ajar::robot::ToString(kind));
}
BENCHMARK(BM_ControlCycle)->Arg(static_cast<int>(ajar::robot::ControllerKind::kJoint))
    ->Arg(static_cast<int>(ajar::robot::ControllerKind::kFollow));

// The Bullet step of the LWR-and-door scene with the grasp closed (no controller).
void BM_BulletStepLwrAndDoor(benchmark::State& state) {
  const auto& world = World();
  const int door = *world.FindMechanism("cupboard_door");
  ajar::physics::BulletWorld sim(world.gravity_W, world.time_step_s);
  // The grasped start of the door episode: the model pose whose hand is at the handle.
  ajar::geometry::KinematicsData data(Chain());
  VectorJ q(7);
  q << 0.0, 0.64, 0.0, 1.13, 0.0, -0.2, 0.0;
  sim.AddArm(Chain(), world.robot.X_WB, q);
  sim.AddMechanism(world.mechanisms[door]);
  sim.AddFurniture(world.furniture.front());
  VectorJ g(7);
  for (auto _ : state) {
    ajar::geometry::ForwardKinematics(Chain(), world.robot.X_WB, sim.ReadArm().q, &data);
    ajar::geometry::GravityTorques(Chain(), data, world.gravity_W, &g);
    sim.SetArmTorques(g);
    sim.Step();
  }
}
BENCHMARK(BM_BulletStepLwrAndDoor);

// Steps `Scene` (physics::ReferenceArmAndDoor or bench::MujocoArmAndDoor) of the kitchen's LWR at
// its grasped start on cupboard_left, with the gravity torques there (physics::ReferenceStartOn).
template <typename Scene>
void StepRawScene(benchmark::State& state) {
  const ajar::config::WorldSpec& kitchen = Kitchen();
  const ajar::geometry::KinematicChain chain = ajar::robot::LoadRobotChain(kitchen.robot);
  const auto& door =
      kitchen.mechanisms.at(static_cast<std::size_t>(*kitchen.FindMechanism("cupboard_left")));
  const auto start = ajar::physics::ReferenceStartOn(chain, kitchen.robot, door, kitchen.gravity_W);
  if (!start) {
    state.SkipWithError("no start grasp on cupboard_left");
    return;
  }
  Scene scene(chain, kitchen.robot.X_WB, start->q_rad, door, kitchen.gravity_W,
              kitchen.time_step_s);
  for (auto _ : state) {
    scene.SetArmTorques(start->g_Nm);
    scene.Step();
  }
  benchmark::DoNotOptimize(scene.door_angle_rad());
}

// Plain Bullet's step of an arm holding a door (physics::ReferenceArmAndDoor: Bullet's defaults,
// contacts on, none of ajar's scene). bench/perf_table.py divides ajar's per-step figures by it.
void BM_RawBulletArmAndDoorStep(benchmark::State& state) {
  StepRawScene<ajar::physics::ReferenceArmAndDoor>(state);
}
BENCHMARK(BM_RawBulletArmAndDoorStep);

#ifdef AJAR_HAVE_MUJOCO
// The same scene in MuJoCo (bench/mujoco_reference.h: MuJoCo's defaults), a peer column of
// bench/perf_table.py; built where libmujoco-dev is installed.
void BM_RawMujocoArmAndDoorStep(benchmark::State& state) {
  StepRawScene<ajar::bench::MujocoArmAndDoor>(state);
}
BENCHMARK(BM_RawMujocoArmAndDoorStep);
#endif

// Runs mechanism `index` of `world` once per iteration (set-up, IK, the 1 kHz loop to the target)
// and reports the real-time factor (counter "real_time_factor") and the simulated time.
void RunEpisodes(benchmark::State& state, const ajar::config::WorldSpec& world, int index) {
  double sim_time = 0, wall_time = 0;
  for (auto _ : state) {
    const ajar::sim::EpisodeResult r = ajar::sim::RunEpisode(world, index, {});
    if (!r.success) state.SkipWithError((r.mechanism + " episode failed: " + r.reason).c_str());
    sim_time += r.sim_time_s;
    wall_time += r.wall_time_s;
  }
  state.counters["real_time_factor"] = sim_time / wall_time;
  state.counters["sim_s_per_episode"] = sim_time / static_cast<double>(state.iterations());
  state.SetLabel(world.mechanisms[static_cast<std::size_t>(index)].name);
}

// The default world's door to 80 degrees (must stay >= 50x real time).
void BM_DoorEpisode(benchmark::State& state) {
  RunEpisodes(state, World(), *World().FindMechanism("cupboard_door"));
}
BENCHMARK(BM_DoorEpisode)->Unit(benchmark::kMillisecond)->Iterations(5);

const ajar::config::WorldSpec& MobileWorld() {
  static const ajar::config::WorldSpec world =
      ajar::config::LoadWorldFile(std::string(AJAR_SOURCE_DIR) + "/worlds/mobile.yaml");
  return world;
}

// One episode of the mobile manipulator (worlds/mobile.yaml; arg 0: the 0.9 m door to 90 deg,
// 1: the drawer 0.45 m; must stay >= 30x real time).
void BM_MobileEpisode(benchmark::State& state) {
  RunEpisodes(state, MobileWorld(), static_cast<int>(state.range(0)));
}
BENCHMARK(BM_MobileEpisode)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(3);

// One control cycle of the mobile manipulator: model, estimator, eqs. (4)-(5), admittance, the
// zone's FCL distances, the platform's distances to the map (none near at this pose), the base
// law, compensation and the posture term.
void BM_MobileControlCycle(benchmark::State& state) {
  const auto& world = MobileWorld();
  const ajar::geometry::KinematicChain chain = ajar::robot::LoadRobotChain(world.robot);
  const ajar::geometry::PlatformModel platform = ajar::robot::LoadRobotPlatform(world.robot);
  const ajar::geometry::Payload sensor = ajar::robot::LoadWristSensor(world.robot, chain);
  const ajar::geometry::CollisionWorld map = ajar::sim::BuildCollisionWorld(world);
  ajar::robot::MobileRobotController controller(world.params, chain, platform,
                                              *world.robot.mobile_base, sensor, world.gravity_W,
                                              world.time_step_s, &map);
  ajar::robot::RobotState robot;
  robot.q.resize(6);
  for (int i = 0; i < 6; ++i) robot.q[i] = world.robot.seed_posture_rad[i];
  robot.qdot = VectorJ::Constant(6, 0.01);
  robot.has_wrench = robot.has_base = true;
  robot.base_pose_W = Eigen::Vector3d(-0.1, -0.35, 0.0);
  controller.Start(robot, ajar::robot::TaskHint{});
  ajar::robot::RobotCommand command;
  for (auto _ : state) {
    robot.q[0] += 1e-7;
    controller.Update(robot, &command);
    benchmark::DoNotOptimize(command.qdot_rad_per_s.data());
  }
}
BENCHMARK(BM_MobileControlCycle);

// Reading worlds/kitchen.yaml (its parameter file, the LWR's and the cabinet's URDF) and building
// its whole Bullet scene: the arm, the furniture and every mechanism, the grasp closed. Must stay
// under 50 ms.
void BM_LoadKitchenAndSetUpScene(benchmark::State& state) {
  const std::string path = std::string(AJAR_SOURCE_DIR) + "/worlds/kitchen.yaml";
  for (auto _ : state) {
    const ajar::config::WorldSpec world = ajar::config::LoadWorldFile(path);
    const ajar::geometry::KinematicChain chain = ajar::geometry::KinematicChain::FromUrdfFile(
        world.robot.urdf_path, world.robot.base_link, world.robot.ee_link);
    VectorJ q(chain.num_joints());
    for (int i = 0; i < chain.num_joints(); ++i) q[i] = world.robot.seed_posture_rad[i];
    ajar::physics::BulletWorld sim(world.gravity_W, world.time_step_s);
    sim.AddArm(chain, world.robot.X_WB, q);
    for (const auto& furniture : world.furniture) sim.AddFurniture(furniture);
    for (const auto& mechanism : world.mechanisms) sim.AddMechanism(mechanism);
    sim.Grasp(0);
    benchmark::DoNotOptimize(sim.time_s());
  }
}
BENCHMARK(BM_LoadKitchenAndSetUpScene)->Unit(benchmark::kMillisecond);

// One distance cycle of the LWR against the robot's collision model of worlds/kitchen.yaml (its
// furniture and every mechanism closed, 17 objects): forward kinematics, the link shapes placed
// (ArmCollisionShapes), and the signed distance of each of them (all 8 links) to the kitchen.
// Counters: the nearest distance found, the shapes on each side, link-shape queries per second.
void BM_ArmDistanceToKitchen(benchmark::State& state) {
  const ajar::config::WorldSpec kitchen =
      ajar::config::LoadWorldFile(std::string(AJAR_SOURCE_DIR) + "/worlds/kitchen.yaml");
  const ajar::geometry::KinematicChain chain = ajar::geometry::KinematicChain::FromUrdfFile(
      kitchen.robot.urdf_path, kitchen.robot.base_link, kitchen.robot.ee_link);
  const ajar::geometry::CollisionWorld model = ajar::sim::BuildCollisionWorld(kitchen);
  ajar::geometry::KinematicsData data(chain);
  VectorJ q(chain.num_joints());
  for (int i = 0; i < chain.num_joints(); ++i) q[i] = kitchen.robot.seed_posture_rad[i];
  q[0] = 0.3;  // turned a little towards the left cupboard door
  std::vector<ajar::geometry::LinkShape> shapes;
  double nearest_m = 0;
  for (auto _ : state) {
    ajar::geometry::ForwardKinematics(chain, kitchen.robot.X_WB, q, &data);
    ajar::geometry::ArmCollisionShapes(chain, data, &shapes);
    nearest_m = std::numeric_limits<double>::infinity();
    for (const auto& link : shapes)
      nearest_m = std::min(nearest_m, model.SignedDistance(link.shape, link.X_WS)->distance_m);
    benchmark::DoNotOptimize(nearest_m);
  }
  state.counters["nearest_m"] = nearest_m;
  state.counters["link_shapes"] = static_cast<double>(shapes.size());
  state.counters["world_shapes"] = model.num_shapes();
  state.counters["link_queries_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations() * shapes.size()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ArmDistanceToKitchen)->Unit(benchmark::kMicrosecond);

// The FCL part of the mobile manipulator's control cycle (paper Sec. 2.3's critical zone, bar
// < 10 us): ur5_mobile.urdf at its ready posture on a platform turned 30 deg, forward kinematics
// and the signed distance of each checked link (forearm to hand: 4 links, 5 capsules) to the zone
// 0.10 m around the platform; Arg 0 a box zone, 1 a cylinder zone. Counters: the nearest distance,
// the capsules, capsule queries per second.
void BM_BaseZoneDistances(benchmark::State& state) {
  const std::string urdf = std::string(AJAR_SOURCE_DIR) + "/worlds/robots/ur5_mobile.urdf";
  const auto chain =
      ajar::geometry::KinematicChain::FromUrdfFile(urdf, "base_link", "grasp_point");
  const auto platform = ajar::geometry::ReadPlatform(urdf, "mobile_base", "base_link");
  ajar::geometry::BaseZoneParams params;
  params.shape = state.range(0) == 0 ? ajar::geometry::BaseZoneParams::Shape::kBox
                                     : ajar::geometry::BaseZoneParams::Shape::kCylinder;
  params.margin_m = 0.10;
  params.height_m = 0;
  params.first_link = 3;
  const ajar::geometry::BaseZone zone(chain, platform, params);
  Eigen::Isometry3d X_WP = Eigen::Isometry3d::Identity();
  X_WP.translation() = Eigen::Vector3d(1, 2, 0);
  X_WP.rotate(Eigen::AngleAxisd(M_PI / 6, Eigen::Vector3d::UnitZ()));
  VectorJ q(6);
  q << -21, -104, 95, 9, 69, 0;  // deg, the ready posture of the URDF's header
  q *= M_PI / 180;
  ajar::geometry::KinematicsData data(chain);
  std::vector<ajar::geometry::ZoneDistance> distances(static_cast<std::size_t>(zone.num_links()));
  double nearest_m = 0;
  for (auto _ : state) {
    q[0] += 1e-9;
    ajar::geometry::ForwardKinematics(chain, X_WP * platform.X_PA, q, &data);
    const int count = zone.Distances(data, X_WP, distances.data());
    nearest_m = std::numeric_limits<double>::infinity();
    for (int i = 0; i < count; ++i)
      nearest_m = std::min(nearest_m, distances[static_cast<std::size_t>(i)].distance_m);
    benchmark::DoNotOptimize(nearest_m);
  }
  state.SetLabel(state.range(0) == 0 ? "box zone" : "cylinder zone");
  state.counters["nearest_m"] = nearest_m;
  state.counters["capsules"] = static_cast<double>(zone.capsules().size());
  state.counters["capsule_queries_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations() * zone.capsules().size()),
                         benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BaseZoneDistances)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// One state validity check of the approach planner (ArmCollisionChecker::IsValid: forward
// kinematics, the LWR's 9 link shapes against the kitchen's 27 with a 2 cm clearance, its 21
// self pairs with 1 cm) at the start grasp's seed posture turned towards the left cupboard door;
// Arg 1 with the bounding-box prefilter, 0 without (every pair solved by GJK). The probe:
// 0.4 us with a prefilter, 12 us without.
void BM_ArmValidityCheck(benchmark::State& state) {
  const ajar::geometry::KinematicChain chain = ajar::robot::LoadRobotChain(Kitchen().robot);
  const ajar::geometry::CollisionWorld model = ajar::sim::BuildCollisionWorld(Kitchen());
  const bool prefilter = state.range(0) == 1;
  ajar::geometry::ArmCollisionChecker checker(chain, Kitchen().robot.X_WB, model, 0.01, prefilter);
  VectorJ q(chain.num_joints());
  for (int i = 0; i < chain.num_joints(); ++i) q[i] = Kitchen().robot.seed_posture_rad[i];
  q[0] = 0.3;
  bool valid = false;
  for (auto _ : state) {
    q[0] += 1e-9;
    valid = checker.IsValid(q, {0.02, 0.01, -1});
    benchmark::DoNotOptimize(valid);
  }
  state.SetLabel(prefilter ? "prefilter" : "no prefilter");
  state.counters["valid"] = valid;
}
BENCHMARK(BM_ArmValidityCheck)->Arg(1)->Arg(0)->Unit(benchmark::kMicrosecond);

// The whole approach plan (PlanApproach with sim::StartApproachOptions of the kitchen's parameter
// file, seed 1) from the kitchen's
// home to each of its mechanisms (Arg: the mechanism's index): pre-grasp IK, the transit (OMPL if
// the straight joint segment is not free), simplification, re-validation and timing. Read the
// median of the repetitions; the bar is 50 ms. Counters: the path's clearance, whether the transit
// was straight, the transit's and the grasp line's durations.
void BM_PlanKitchenApproach(benchmark::State& state) {
  const ajar::config::WorldSpec& kitchen = Kitchen();
  const ajar::geometry::KinematicChain chain = ajar::robot::LoadRobotChain(kitchen.robot);
  const ajar::geometry::CollisionWorld model = ajar::sim::BuildCollisionWorld(kitchen);
  const auto& mechanism = kitchen.mechanisms.at(static_cast<std::size_t>(state.range(0)));
  const ajar::geometry::ApproachRequest request = ajar::sim::StartApproachRequest(
      kitchen, chain, model, mechanism, ajar::sim::RobotHome(kitchen));
  const ajar::geometry::ApproachOptions options =
      ajar::sim::StartApproachOptions(ajar::sim::WorldApproachParams(kitchen), 1);
  ajar::geometry::ApproachPlan plan;
  for (auto _ : state) {
    plan = ajar::geometry::PlanApproach(chain, kitchen.robot.X_WB, model, request, options);
    benchmark::DoNotOptimize(plan.status);
  }
  state.SetLabel(mechanism.name + ": " + ajar::geometry::ApproachStatusName(plan.status));
  state.counters["clearance_m"] = plan.path_clearance_m;
  state.counters["straight"] = plan.straight_transit;
  state.counters["transit_s"] = plan.transit.duration_s();
  state.counters["grasp_s"] = plan.grasp.duration_s();
}
BENCHMARK(BM_PlanKitchenApproach)->DenseRange(0, 9)->Unit(benchmark::kMillisecond)
    ->Iterations(1)->Repetitions(5)->ReportAggregatesOnly(true);

// The mobile manipulator's approach plans from its home in worlds/mobile.yaml (seed 1) to each
// mechanism (Arg: the mechanism's index): the base's placement and path (sim::PlanBase) and the
// arm's plan from the placed base (sim::PlanMobileArm), what an episode plans (it plans the arm
// from where the base actually stopped, a few millimetres off). The median is read against the
// approach's 50 ms bar. Counters: the placement's travel and limit margin, the base path's
// waypoints and duration, the arm plan's share.
void BM_PlanMobileApproach(benchmark::State& state) {
  const ajar::config::WorldSpec& world = MobileWorld();
  const ajar::geometry::KinematicChain chain = ajar::robot::LoadRobotChain(world.robot);
  const ajar::geometry::PlatformModel platform = ajar::robot::LoadRobotPlatform(world.robot);
  const ajar::geometry::CollisionWorld model = ajar::sim::BuildCollisionWorld(world);
  const auto& mechanism = world.mechanisms.at(static_cast<std::size_t>(state.range(0)));
  const ajar::controller::VectorJ home = ajar::sim::RobotHome(world);
  ajar::sim::BasePlan base;
  ajar::geometry::ApproachPlan arm;
  for (auto _ : state) {
    base = ajar::sim::PlanBase(world, chain, platform, model, mechanism, home, 1);
    arm = ajar::sim::PlanMobileArm(world, chain, platform, model, mechanism, base.placement.pose_W,
                                   home, 1);
    benchmark::DoNotOptimize(arm.status);
  }
  state.SetLabel(mechanism.name + ": base " + ajar::geometry::ApproachStatusName(base.status) +
                 ", arm " + ajar::geometry::ApproachStatusName(arm.status));
  state.counters["travel_m"] = base.placement.travel_m;
  state.counters["margin"] = base.placement.limit_margin;
  state.counters["base_waypoints"] = static_cast<double>(base.trajectory.waypoints().size());
  state.counters["base_s"] = base.trajectory.duration_s();
  state.counters["arm_ms"] = arm.plan_time_ms;
}
BENCHMARK(BM_PlanMobileApproach)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)
    ->Iterations(1)->Repetitions(5)->ReportAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
