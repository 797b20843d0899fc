// Collision meshes: hulls worked out by hand (a box with an inner vertex, a concave L, a scaled
// tetrahedron), FCL distances and witness points to a hull, package:// and file:// resolution,
// and every bad mesh input failing at the URDF's line, naming the file and what was expected.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include "ajar/geometry/articulated_object.h"
#include "ajar/geometry/collision_world.h"
#include "ajar/geometry/convex_hull.h"
#include "ajar/geometry/kinematic_chain.h"
#include "ajar/geometry/mesh.h"
#include "test_text.h"

namespace ajar::geometry {
namespace {

namespace fs = std::filesystem;
using test_support::Contains;

const std::string kData = std::string(AJAR_SOURCE_DIR) + "/tests/geometry/data";
const std::string kMeshes = kData + "/meshes";
// assimp stores vertices as floats: a mesh file's coordinates come back to 1e-7 relative.
constexpr double kVolumeTolerance_m3 = 1e-9;
constexpr double kFloatRelative = 1e-6;

Eigen::AlignedBox3d Bounds(const ConvexHull& hull) {
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& v : hull.vertices) box.extend(v);
  return box;
}

// Sets an environment variable for one test and puts the old value back.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() {
    if (old_) setenv(name_, old_->c_str(), 1);
    else unsetenv(name_);
  }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

// A one-joint chain whose link carries `collision` (a <collision> element), written to a file in a
// fresh folder of the test's own; the <mesh> is on line 9.
std::string WriteChainUrdf(const std::string& test_name, const std::string& collision) {
  const fs::path dir = fs::temp_directory_path() / ("ajar_mesh_test_" + test_name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = (dir / "robot.urdf").string();
  std::ofstream(path) << R"(<robot name="r">
  <link name="base"/>
  <joint name="j" type="revolute">
    <parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
  </joint>
  <link name="arm">
    <inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    )" << collision << R"(
  </link>
</robot>
)";
  return path;
}

TEST(ConvexHullTest, BoxWithAnInnerVertexHasEightCornersAndTwelveTriangles) {
  const std::shared_ptr<const ConvexHull> hull =
      LoadMeshHull(kMeshes + "/box.obj", Eigen::Vector3d::Ones());
  EXPECT_EQ(hull->vertices.size(), 8u);
  EXPECT_EQ(hull->triangles.size(), 12u);
  EXPECT_NEAR(hull->volume_m3, 0.2 * 0.1 * 0.05, kVolumeTolerance_m3);
  const Eigen::AlignedBox3d box = Bounds(*hull);
  EXPECT_TRUE(box.min().isApprox(Eigen::Vector3d(0.2, -0.05, -0.025), kFloatRelative));
  EXPECT_TRUE(box.max().isApprox(Eigen::Vector3d(0.4, 0.05, 0.025), kFloatRelative));
  // Every triangle faces out: the centre is behind each one.
  const Eigen::Vector3d centre(0.3, 0, 0);
  for (const auto& t : hull->triangles) {
    const Eigen::Vector3d& a = hull->vertices[t[0]];
    const Eigen::Vector3d n = (hull->vertices[t[1]] - a).cross(hull->vertices[t[2]] - a);
    EXPECT_LT(n.dot(centre - a), 0);
  }
}

TEST(ConvexHullTest, ConcaveLShapeBecomesTheHullOfBothSubMeshes) {
  // The L (0,0) (0.2,0) (0.2,0.05) (0.05,0.05) (0.05,0.2) (0,0.2) in x-z, 0.1 m deep: its hull
  // cuts the corner triangle (0.2,0.05) (0.2,0.2) (0.05,0.2) off the 0.2 x 0.2 square, so
  // (0.04 - 0.15^2 / 2) x 0.1 = 0.002875 m^3; the mesh itself holds 0.00175 m^3.
  const std::shared_ptr<const ConvexHull> hull =
      LoadMeshHull(kMeshes + "/l_shape.obj", Eigen::Vector3d::Ones());
  EXPECT_NEAR(hull->volume_m3, 0.002875, kVolumeTolerance_m3);
  EXPECT_EQ(hull->vertices.size(), 10u);  // the inner corner (0.05, y, 0.05) is not a corner
  const Eigen::AlignedBox3d box = Bounds(*hull);
  EXPECT_TRUE((box.min() - Eigen::Vector3d(0, 0, 0)).norm() < 1e-7);
  EXPECT_TRUE(box.max().isApprox(Eigen::Vector3d(0.2, 0.1, 0.2), kFloatRelative));
}

TEST(ConvexHullTest, StlTetrahedronScaledPerAxis) {
  const std::shared_ptr<const ConvexHull> unit =
      LoadMeshHull(kMeshes + "/tetra.stl", Eigen::Vector3d::Ones());
  EXPECT_EQ(unit->vertices.size(), 4u);
  EXPECT_NEAR(unit->volume_m3, 0.1 * 0.1 * 0.1 / 6, kVolumeTolerance_m3);
  const std::shared_ptr<const ConvexHull> scaled =
      LoadMeshHull(kMeshes + "/tetra.stl", Eigen::Vector3d(2, 1, 0.5));
  EXPECT_NEAR(scaled->volume_m3, 0.1 * 0.1 * 0.1 / 6, kVolumeTolerance_m3);  // x 2, z / 2
  EXPECT_TRUE(Bounds(*scaled).max().isApprox(Eigen::Vector3d(0.2, 0.1, 0.05), kFloatRelative));
}

TEST(ConvexHullTest, PointsThatSpanNoVolumeAreRejected) {
  EXPECT_THROW(ComputeConvexHull({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}), std::invalid_argument);
  EXPECT_THROW(ComputeConvexHull({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}),
               std::invalid_argument);
  EXPECT_THROW(ComputeConvexHull({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}}),
               std::invalid_argument);
}

TEST(ConvexHullTest, ManyPointsOnASphere) {
  // 2000 points on a unit sphere's surface and 500 inside: every surface point is a corner, no
  // inner one, and the hull's volume approaches 4/3 pi from below.
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 2000; ++i) {  // a Fibonacci sphere
    const double z = 1 - 2 * (i + 0.5) / 2000, r = std::sqrt(1 - z * z), phi = i * 2.399963229728653;
    points.emplace_back(r * std::cos(phi), r * std::sin(phi), z);
  }
  for (int i = 0; i < 500; ++i) points.push_back(0.9 * points[static_cast<std::size_t>(i * 3)]);
  const ConvexHull hull = ComputeConvexHull(points);
  EXPECT_EQ(hull.vertices.size(), 2000u);
  EXPECT_EQ(hull.triangles.size(), 2 * 2000u - 4);  // Euler: f = 2v - 4 for a triangulated sphere
  EXPECT_LT(hull.volume_m3, 4.0 / 3 * M_PI);
  EXPECT_GT(hull.volume_m3, 4.0 / 3 * M_PI * 0.995);
}

TEST(MeshCollisionTest, FclDistanceAndWitnessPointsToAHull) {
  CollisionShape hull;
  hull.kind = CollisionShape::Kind::kConvex;
  hull.hull = LoadMeshHull(kMeshes + "/box.obj", Eigen::Vector3d::Ones());
  CollisionWorld world;
  Eigen::Isometry3d X_WS = Eigen::Isometry3d::Identity();
  X_WS.translation() = Eigen::Vector3d(0, 0, 1);
  world.AddShape("box_mesh", hull, X_WS);
  CollisionShape sphere;
  sphere.kind = CollisionShape::Kind::kSphere;
  sphere.radius_m = 0.01;
  // The box spans x in [0.2, 0.4] at z = 1: a sphere at x = 0.5 is 0.09 m from its +x face.
  Eigen::Isometry3d X_WQ = Eigen::Isometry3d::Identity();
  X_WQ.translation() = Eigen::Vector3d(0.5, 0.01, 1.005);
  const std::optional<WorldDistance> d = world.SignedDistance(sphere, X_WQ);
  ASSERT_TRUE(d);
  EXPECT_NEAR(d->distance_m, 0.09, 1e-6);
  EXPECT_EQ(d->object_name, "box_mesh");
  // The witness points: the foot of the perpendicular on the face, and the sphere's point towards
  // it (to FCL's GJK tolerance on a polytope: 2e-5 m measured).
  EXPECT_LT((d->p_W_on_world - Eigen::Vector3d(0.4, 0.01, 1.005)).norm(), 5e-5)
      << d->p_W_on_world.transpose();
  EXPECT_LT((d->p_W_on_query - Eigen::Vector3d(0.49, 0.01, 1.005)).norm(), 5e-5)
      << d->p_W_on_query.transpose();
  EXPECT_NEAR((d->p_W_on_query - d->p_W_on_world).norm(), d->distance_m, 1e-6);
  // 5 mm into the box's +x face: -0.005 m.
  X_WQ.translation() = Eigen::Vector3d(0.405, 0, 1);
  const std::optional<WorldDistance> inside = world.SignedDistance(sphere, X_WQ);
  ASSERT_TRUE(inside);
  EXPECT_NEAR(inside->distance_m, -0.005, 1e-4);
  EXPECT_TRUE(world.Collides(sphere, X_WQ, 0));
}

TEST(MeshResolveTest, PackageFromAjarPackagePathThenRosPackagePath) {
  const std::string urdf = WriteChainUrdf("package", "");
  std::string why;
  {
    const ScopedEnv ajar(kPackagePathEnvVar, "/nonexistent:" + kData + "/packages");
    const ScopedEnv ros("ROS_PACKAGE_PATH", "");
    const std::optional<std::string> path =
        ResolveResourceUri("package://test_meshes/meshes/tetra.stl", urdf, &why);
    ASSERT_TRUE(path) << why;
    EXPECT_EQ(*path, kData + "/packages/test_meshes/meshes/tetra.stl");
  }
  {
    const ScopedEnv ajar(kPackagePathEnvVar, "");
    const ScopedEnv ros("ROS_PACKAGE_PATH", kData + "/packages/test_meshes");  // the package itself
    const std::optional<std::string> path =
        ResolveResourceUri("package://test_meshes/meshes/tetra.stl", urdf, &why);
    ASSERT_TRUE(path) << why;
    EXPECT_EQ(*path, kData + "/packages/test_meshes/meshes/tetra.stl");
  }
  {
    const ScopedEnv ajar(kPackagePathEnvVar, "");
    const ScopedEnv ros("ROS_PACKAGE_PATH", "");
    EXPECT_FALSE(ResolveResourceUri("package://test_meshes/meshes/tetra.stl", urdf, &why));
    EXPECT_TRUE(Contains(why, "package 'test_meshes'"));
    EXPECT_TRUE(Contains(why, "AJAR_PACKAGE_PATH=''"));
    // Found above the referencing file: a URDF inside the packages folder.
    const std::optional<std::string> path = ResolveResourceUri(
        "package://test_meshes/meshes/tetra.stl", kData + "/packages/test_meshes/urdf/r.urdf", &why);
    ASSERT_TRUE(path) << why;
    EXPECT_EQ(*path, kData + "/packages/test_meshes/meshes/tetra.stl");
  }
}

TEST(MeshResolveTest, FileUrisAndRelativeNames) {
  std::string why;
  const std::optional<std::string> absolute =
      ResolveResourceUri("file://" + kMeshes + "/box.obj", "/somewhere/robot.urdf", &why);
  ASSERT_TRUE(absolute) << why;
  EXPECT_EQ(*absolute, kMeshes + "/box.obj");
  const std::optional<std::string> relative =
      ResolveResourceUri("meshes/box.obj", kData + "/robot.urdf", &why);
  ASSERT_TRUE(relative) << why;
  EXPECT_EQ(*relative, kMeshes + "/box.obj");
  EXPECT_FALSE(ResolveResourceUri("meshes/none.obj", kData + "/robot.urdf", &why));
  EXPECT_TRUE(Contains(why, "no file " + kMeshes + "/none.obj"));
}

TEST(MeshUrdfTest, ChainLinkCarriesTheScaledHull) {
  const std::string urdf = WriteChainUrdf(
      "scaled", "<collision><origin xyz=\"0 0 0.5\"/><geometry><mesh filename=\"file://" + kMeshes +
                    "/tetra.stl\" scale=\"2 2 2\"/></geometry></collision>");
  const KinematicChain chain = KinematicChain::FromUrdfFile(urdf, "base", "arm");
  ASSERT_EQ(chain.links()[1].collisions.size(), 1u);
  const CollisionShape& shape = chain.links()[1].collisions[0];
  EXPECT_EQ(shape.kind, CollisionShape::Kind::kConvex);
  EXPECT_EQ(shape.mesh_file, kMeshes + "/tetra.stl");
  EXPECT_NEAR(shape.hull->volume_m3, 8 * 0.1 * 0.1 * 0.1 / 6, kVolumeTolerance_m3);
  EXPECT_TRUE(shape.X_LS.translation().isApprox(Eigen::Vector3d(0, 0, 0.5)));
}

TEST(MeshUrdfTest, MissingMeshFailsAtItsLine) {
  const std::string urdf = WriteChainUrdf(
      "missing", "<collision><geometry><mesh filename=\"meshes/gone.stl\"/></geometry></collision>");
  try {
    KinematicChain::FromUrdfFile(urdf, "base", "arm");
    FAIL() << "no error";
  } catch (const ModelError& e) {
    EXPECT_EQ(e.file(), urdf);
    EXPECT_EQ(e.line(), 9);
    EXPECT_EQ(e.value(), "meshes/gone.stl");
    EXPECT_TRUE(Contains(e.what(), urdf + ":9:"));
    EXPECT_TRUE(Contains(e.what(), "field 'link 'arm' collision mesh filename'"));
    EXPECT_TRUE(Contains(e.what(), "not found: no file " +
                                       (fs::path(urdf).parent_path() / "meshes/gone.stl").string()));
    EXPECT_TRUE(Contains(e.expected(), "an existing mesh file"));
  }
}

TEST(MeshUrdfTest, UnreadableAndFlatMeshesFailAtTheirLine) {
  for (const std::string name : {"garbage.stl", "flat.obj"}) {
    const std::string urdf = WriteChainUrdf(
        "unreadable", "<collision><geometry><mesh filename=\"" + kMeshes + "/" + name +
                          "\"/></geometry></collision>");
    try {
      KinematicChain::FromUrdfFile(urdf, "base", "arm");
      FAIL() << "no error for " << name;
    } catch (const ModelError& e) {
      EXPECT_EQ(e.line(), 9);
      EXPECT_TRUE(Contains(e.what(), kMeshes + "/" + name));
      EXPECT_TRUE(Contains(e.expected(), "a mesh file assimp reads"));
      if (name == "garbage.stl") EXPECT_TRUE(Contains(e.what(), "assimp cannot read it"));
      else EXPECT_TRUE(Contains(e.what(), "spans no volume"));
    }
  }
}

TEST(MeshUrdfTest, UnknownPackageFailsAtItsLine) {
  const ScopedEnv ajar(kPackagePathEnvVar, kData + "/packages");
  const std::string urdf = WriteChainUrdf(
      "package", "<collision><geometry><mesh filename=\"package://no_such_package/m.stl\"/>"
                 "</geometry></collision>");
  try {
    KinematicChain::FromUrdfFile(urdf, "base", "arm");
    FAIL() << "no error";
  } catch (const ModelError& e) {
    EXPECT_EQ(e.line(), 9);
    EXPECT_TRUE(Contains(e.what(), "package 'no_such_package'"));
    EXPECT_TRUE(Contains(e.what(), "AJAR_PACKAGE_PATH='" + kData + "/packages'"));
    EXPECT_TRUE(Contains(e.what(), "ROS_PACKAGE_PATH="));
  }
}

TEST(MeshUrdfTest, FurnitureUrdfWithObjMeshes) {
  // PartNet-Mobility style: a base and a door, each an OBJ.
  const fs::path dir = fs::temp_directory_path() / "ajar_mesh_test_furniture";
  fs::remove_all(dir);
  fs::create_directories(dir / "textured_objs");
  fs::copy_file(kMeshes + "/box.obj", dir / "textured_objs/door.obj");
  fs::copy_file(kMeshes + "/l_shape.obj", dir / "textured_objs/carcass.obj");
  const std::string path = (dir / "mobility.urdf").string();
  std::ofstream(path) << R"(<robot name="cabinet">
  <link name="base"><collision><geometry><mesh filename="textured_objs/carcass.obj"/></geometry></collision></link>
  <joint name="hinge" type="revolute">
    <parent link="base"/><child link="door"/><axis xyz="0 0 1"/>
    <limit lower="0" upper="1.5" effort="10" velocity="1"/>
  </joint>
  <link name="door">
    <inertial><mass value="2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <collision><geometry><mesh filename="textured_objs/door.obj"/></geometry></collision>
  </link>
</robot>
)";
  const ArticulatedObject object = ReadArticulatedObjectUrdf(path);
  ASSERT_EQ(object.moving_shapes.size(), 1u);
  ASSERT_EQ(object.base_shapes.size(), 1u);
  EXPECT_EQ(object.moving_shapes[0].kind, CollisionShape::Kind::kConvex);
  EXPECT_NEAR(object.moving_shapes[0].hull->volume_m3, 0.001, kVolumeTolerance_m3);
  EXPECT_NEAR(object.base_shapes[0].hull->volume_m3, 0.002875, kVolumeTolerance_m3);
  // A missing one fails at its line.
  fs::remove(dir / "textured_objs/door.obj");
  try {
    ReadArticulatedObjectUrdf(path);
    FAIL() << "no error";
  } catch (const ModelError& e) {
    EXPECT_EQ(e.line(), 9);
    EXPECT_TRUE(Contains(e.what(), "textured_objs/door.obj"));
  }
}

}  // namespace
}  // namespace ajar::geometry
