#include "plot_quality.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <optional>
#include <queue>
#include <stdexcept>

#include "ajar/config/world_file.h"
#include "ajar/controller/joint_limit_quality.h"
#include "ajar/controller/mobile_base.h"
#include "ajar/geometry/base_zone.h"
#include "ajar/geometry/inverse_kinematics.h"
#include "ajar/robot/robot_model.h"
#include "ajar/robot/start_grasp.h"
#include "cli_conventions.h"
#include "plot_command.h"
#include "plot_script.h"

namespace ajar::bench {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;
constexpr double kMaxRange_m = 2.0;        // beyond any arm's reach
constexpr int kMaxCellsPerHalfAxis = 100;  // 201 x 201 cells at most
constexpr int kCircleSegments = 72;        // a cylindrical zone's outline
// A neighbour 2 cm away converges in a handful of iterations; a cell out of reach fails fast.
constexpr int kCellIkIterations = 100;

using controller::VectorJ;

// A closed outline in the floor plane, in W: its corners in order.
struct Outline {
  std::string name;
  std::vector<Eigen::Vector2d> points_W;
};

// The map and what the figure marks on it.
struct QualityMap {
  std::vector<double> offsets_m;          // per axis (GridOffsets)
  std::vector<std::optional<VectorJ>> q;  // per cell (iy * side + ix); none: unreachable
  controller::JointLimits limits;         // the arm's, eq. (9)'s
  Eigen::Vector3d p_WE_start = Eigen::Vector3d::Zero();
  Eigen::Vector3d hand_axis_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();  // the arm's base
  double F_start = 0;
  Eigen::Vector3d grad_b_F = Eigen::Vector3d::Zero();  // 1/m, 1/m, 1/rad
  // dF/dx, dF/dy of the map at the start by central differences, 1/m; nan next to unreachable.
  Eigen::Vector2d map_slope_F = Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  std::vector<Outline> outlines;
  int side() const { return static_cast<int>(offsets_m.size()); }
};

// A zone's outline in the floor plane: its box's four corners, or its circle.
Outline ZoneOutline(const std::string& name, const geometry::BaseZone& zone,
                    const Eigen::Isometry3d& X_WP) {
  const geometry::CollisionShape& shape = zone.zone_P();
  const Eigen::Isometry3d X_WZ = X_WP * shape.X_LS;
  std::vector<Eigen::Vector2d> points;
  const auto add = [&](double x, double y) {
    points.push_back((X_WZ * Eigen::Vector3d(x, y, 0)).head<2>());
  };
  if (shape.kind == geometry::CollisionShape::Kind::kCylinder) {
    for (int i = 0; i < kCircleSegments; ++i) {
      const double angle = 2 * M_PI * i / kCircleSegments;
      add(shape.radius_m * std::cos(angle), shape.radius_m * std::sin(angle));
    }
  } else {
    const Eigen::Vector2d half = shape.box_size_m.head<2>() / 2;
    for (const auto& [sx, sy] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}})
      add(sx * half.x(), sy * half.y());
  }
  return {name, points};
}

// The platform's own footprint and the critical zone around it, the platform where `robot` starts.
std::vector<Outline> BaseOutlines(const config::WorldSpec& world, const robot::RobotSpec& robot,
                                  const geometry::KinematicChain& chain) {
  if (!robot.mobile_base || !world.params.mobile) return {};
  const geometry::PlatformModel platform = robot::LoadRobotPlatform(world.robot);
  const Eigen::Isometry3d& X_WP = robot.mobile_base->X_WP;
  geometry::BaseZoneParams body = world.params.mobile->zone;  // the platform's boxes alone
  body.shape = geometry::BaseZoneParams::Shape::kBox;
  body.margin_m = 0;
  body.height_m = 0;
  return {
      ZoneOutline("platform", geometry::BaseZone(chain, platform, body), X_WP),
      ZoneOutline("zone", geometry::BaseZone(chain, platform, world.params.mobile->zone), X_WP)};
}

// Eq. (9)'s gradient with respect to base motion (dx, dy, dyaw) at q, the hand held still.
Eigen::Vector3d BaseGradient(const robot::ControllerParams& params, const robot::RobotSpec& robot,
                             const geometry::KinematicChain& chain, const VectorJ& q) {
  geometry::KinematicsData data(chain);
  geometry::ForwardKinematics(chain, robot.X_WB, q, &data);
  controller::Jacobian6 J(6, chain.num_joints());
  geometry::EndEffectorJacobian(chain, data, &J);
  const Eigen::Vector3d p_WP =
      robot.mobile_base ? robot.mobile_base->X_WP.translation() : robot.X_WB.translation();
  return controller::BaseQualityGradient(
      J, controller::BaseMotionJacobian(data.X_WE.translation(), p_WP), q, chain.limits(),
      params.pinv_damping);
}

// The map of the start grasp on mechanism `index`; nullopt if that grasp is out of reach.
std::optional<QualityMap> ComputeMap(const config::WorldSpec& world, int index, double range_m,
                                     double resolution_m) {
  const geometry::KinematicChain chain = robot::LoadRobotChain(world.robot);
  const robot::RobotSpec robot = world.RobotForTask(index);  // where it starts for this task
  const Eigen::Vector3d& p_WH = world.mechanisms[index].p_WH;
  const auto start =
      robot::SolveStartGrasp(chain, robot, p_WH, robot::StartGraspSeed(chain, robot, p_WH));
  if (!start) return std::nullopt;
  QualityMap map;
  map.limits = chain.limits();
  map.offsets_m = GridOffsets(range_m, resolution_m);
  const int side = map.side();
  map.q.resize(static_cast<std::size_t>(side * side));
  map.p_WE_start = p_WH;
  map.p_WB = robot.X_WB.translation();
  map.F_start = controller::JointLimitQuality(start->q, map.limits);
  map.grad_b_F = BaseGradient(world.params, robot, chain, start->q);
  map.outlines = BaseOutlines(world, robot, chain);

  geometry::IkTarget target = robot::StartGraspTarget(robot, p_WH);
  map.hand_axis_W = target.direction_W.value_or(Eigen::Vector3d::Zero());
  geometry::IkOptions ik = robot::StartGraspIkOptions();
  ik.limit_margin_rad = 0;
  ik.max_iterations = kCellIkIterations;
  ContinueFromCentre(side, [&](int cell, int seed) {
    if (seed == kNoSeed) {
      map.q[cell] = start->q;
      return true;
    }
    target.p_WE = p_WH + Eigen::Vector3d(map.offsets_m[cell % side], map.offsets_m[cell / side], 0);
    const auto solved = geometry::SolveIk(chain, robot.X_WB, target, *map.q[seed], ik);
    if (solved) map.q[cell] = solved->q;
    return solved.has_value();
  });

  const int centre = side / 2 * side + side / 2;
  const auto F = [&](int cell) {
    return map.q[cell] ? controller::JointLimitQuality(*map.q[cell], map.limits)
                       : std::numeric_limits<double>::quiet_NaN();
  };
  if (side >= 3) {
    map.map_slope_F =
        Eigen::Vector2d(F(centre + 1) - F(centre - 1), F(centre + side) - F(centre - side)) /
        (2 * resolution_m);
  }
  return map;
}

void WriteCsv(const std::string& path, const QualityMap& map, const config::WorldSpec& world,
              const std::string& mechanism) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) throw std::runtime_error("cannot write the CSV file '" + path + "'");
  const auto vector = [f](const char* key, const auto& v) {
    std::fprintf(f, "# %s:", key);
    for (int i = 0; i < v.size(); ++i) std::fprintf(f, " %.9g", v[i]);
    std::fprintf(f, "\n");
  };
  std::fprintf(f,
               "# ajar plot quality: eq. (9)'s F over the hand's floor-plane position "
               "(Lutscher & Cheng, Fig. 1)\n");
  std::fprintf(
      f, "# world: %s\n# mechanism: %s\n# robot: %s\n# has_base: %d\n", world.path.c_str(),
      mechanism.c_str(),
      world.robot.model.empty() ? world.robot.urdf_path.c_str() : world.robot.model.c_str(),
      world.robot.mobile_base ? 1 : 0);
  vector("hand_start_W_m", map.p_WE_start);
  vector("hand_axis_W", map.hand_axis_W);
  vector("arm_base_W_m", map.p_WB);
  std::fprintf(f, "# F_start: %.9g\n", map.F_start);
  vector("grad_b_F", map.grad_b_F);
  vector("map_slope_F", map.map_slope_F);
  for (const Outline& outline : map.outlines) {
    std::fprintf(f, "# outline %s:", outline.name.c_str());
    for (const Eigen::Vector2d& p : outline.points_W) std::fprintf(f, " %.6f %.6f", p.x(), p.y());
    std::fprintf(f, "\n");
  }
  const controller::JointLimits& limits = map.limits;
  const int n = static_cast<int>(limits.lower.size());
  std::fprintf(f, "dx_m,dy_m,x_m,y_m,reachable,F,min_limit_margin_deg");
  for (int i = 0; i < n; ++i) std::fprintf(f, ",q%d_rad", i);
  std::fprintf(f, "\n");
  const int side = map.side();
  for (int cell = 0; cell < side * side; ++cell) {
    const double dx = map.offsets_m[cell % side], dy = map.offsets_m[cell / side];
    std::fprintf(f, "%.6f,%.6f,%.6f,%.6f", dx, dy, map.p_WE_start.x() + dx,
                 map.p_WE_start.y() + dy);
    const std::optional<VectorJ>& q = map.q[cell];
    if (!q) {
      std::fprintf(f, ",0,nan,nan");
      for (int i = 0; i < n; ++i) std::fprintf(f, ",nan");
    } else {
      const double margin =
          std::min((*q - limits.lower).minCoeff(), (limits.upper - *q).minCoeff());
      std::fprintf(f, ",1,%.9g,%.4f", controller::JointLimitQuality(*q, limits),
                   margin * kRadToDeg);
      for (int i = 0; i < n; ++i) std::fprintf(f, ",%.9g", (*q)[i]);
    }
    std::fprintf(f, "\n");
  }
  const bool ok = std::ferror(f) == 0;
  if (std::fclose(f) != 0 || !ok)
    throw std::runtime_error("cannot write the CSV file '" + path + "'");
}

void PrintSummary(const QualityMap& map, const std::string& mechanism, const std::string& world) {
  int reachable = 0;
  for (const auto& q : map.q) reachable += q ? 1 : 0;
  std::printf("plot quality: '%s' of %s, the hand at (%.3f, %.3f, %.3f) m\n", mechanism.c_str(),
              world.c_str(), map.p_WE_start.x(), map.p_WE_start.y(), map.p_WE_start.z());
  std::printf(
      "  F at the start grasp %.5f (0 at mid-range, -0.125 with every joint at a limit); "
      "%d of %zu cells reachable\n",
      map.F_start, reachable, map.q.size());
  std::printf("  the map's slope at the start (central differences): dF/dx %.4f, dF/dy %.4f 1/m\n",
              map.map_slope_F.x(), map.map_slope_F.y());
  std::printf(
      "  the base law's local gradient (hand held still): grad_b F (%.4f, %.4f) 1/m, "
      "yaw %.4f 1/rad\n",
      map.grad_b_F.x(), map.grad_b_F.y(), map.grad_b_F.z());
  std::printf(
      "  (a base step +db moves the hand by -db relative to the base: on the map F rises "
      "along -grad_b F)\n");
}

}  // namespace

std::vector<double> GridOffsets(double range_m, double resolution_m) {
  const int k = static_cast<int>(std::floor(range_m / resolution_m + 1e-9));
  std::vector<double> offsets;
  for (int i = -k; i <= k; ++i) offsets.push_back(i * resolution_m);
  return offsets;
}

std::vector<int> ContinueFromCentre(int side,
                                    const std::function<bool(int cell, int seed)>& solve) {
  const int centre = side / 2;
  const auto distance2 = [&](int cell) {
    const int dx = cell % side - centre, dy = cell / side - centre;
    return dx * dx + dy * dy;
  };
  std::vector<int> seed_of(static_cast<std::size_t>(side * side), kUnreachable);
  using Attempt = std::array<int, 4>;  // distance2(cell), cell, distance2(seed), seed
  std::priority_queue<Attempt, std::vector<Attempt>, std::greater<>> attempts;
  attempts.push({0, centre * side + centre, -1, kNoSeed});
  while (!attempts.empty()) {
    const auto [cell_distance2, cell, seed_distance2, seed] = attempts.top();
    attempts.pop();
    if (seed_of[cell] != kUnreachable || !solve(cell, seed)) continue;
    seed_of[cell] = seed;
    const int ix = cell % side, iy = cell / side;
    for (int ny = std::max(iy - 1, 0); ny <= std::min(iy + 1, side - 1); ++ny) {
      for (int nx = std::max(ix - 1, 0); nx <= std::min(ix + 1, side - 1); ++nx) {
        const int neighbour = ny * side + nx;
        if (seed_of[neighbour] == kUnreachable)
          attempts.push({distance2(neighbour), neighbour, cell_distance2, cell});
      }
    }
  }
  return seed_of;
}

PlotQualityCommand::PlotQualityCommand(CLI::App* app) : world_path_(AJAR_DEFAULT_WORLD) {
  quality_ = PlotCommand(app)->add_subcommand(
      "quality",
      "The paper's Figure 1: eq. (9)'s F over the hand's floor-plane position around "
      "the start grasp (bench/plot_quality.h)");
  quality_->add_option("--world", world_path_, "World file (YAML)")->check(CLI::ExistingFile);
  quality_->add_option("--mechanism", mechanism_name_,
                       "The mechanism whose start grasp is mapped (default: the first)");
  quality_->add_option("--params", params_path_, "Controller parameter file (default: the world's)")
      ->check(CLI::ExistingFile);
  quality_->add_option("--out", out_path_, "The figure (PNG)")->capture_default_str();
  quality_->add_option("--csv", csv_path_, "The map as CSV (default: --out with extension .csv)");
  quality_->add_option("--range", range_m_, "Half-width of the map around the hand, m")
      ->capture_default_str();
  quality_->add_option("--resolution", resolution_m_, "Spacing of the map's cells, m")
      ->capture_default_str();
}

int PlotQualityCommand::Run() const {
  const auto usage = [](const std::string& message) {
    std::cerr << "ajar plot quality: " << message << "\n";
    return kExitUsage;
  };
  const auto text = [](double value) { return Formatted("%g", value); };
  if (!std::isfinite(range_m_) || range_m_ <= 0 || range_m_ > kMaxRange_m)
    return usage("--range: expected a half-width in (0, 2] m, got " + text(range_m_));
  if (!std::isfinite(resolution_m_) || resolution_m_ <= 0 || resolution_m_ > range_m_)
    return usage("--resolution: expected a spacing in (0, --range] m, got " + text(resolution_m_));
  if (range_m_ / resolution_m_ > kMaxCellsPerHalfAxis + 1e-9)
    return usage("--resolution: " + text(resolution_m_) + " m puts more than " +
                 std::to_string(kMaxCellsPerHalfAxis) +
                 " cells between the centre and the edge of " + "--range " + text(range_m_) + " m");

  const config::WorldSpec world = config::LoadWorldFile(world_path_, params_path_);
  int index = 0;
  if (!mechanism_name_.empty()) {
    const std::optional<int> found = world.FindMechanism(mechanism_name_);
    if (!found) return usage(NoSuchMechanism(world_path_, mechanism_name_));
    index = *found;
  }
  const std::string& mechanism = world.mechanisms[index].name;
  const std::optional<QualityMap> map = ComputeMap(world, index, range_m_, resolution_m_);
  if (!map) {
    std::cerr << "ajar plot quality: the start grasp on '" << mechanism << "' of " << world_path_
              << " is out of the robot's reach (no-ik): there is no configuration to map\n";
    return kExitInputError;
  }
  const std::string csv_path = CsvPathFor(out_path_, csv_path_);
  WriteCsv(csv_path, *map, world, mechanism);
  PrintSummary(*map, mechanism, world_path_);
  std::fflush(stdout);
  return DrawFigure("ajar plot quality", "quality.py", csv_path, out_path_);
}

}  // namespace ajar::bench
