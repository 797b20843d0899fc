#include "ajar/geometry/mesh.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <vector>

namespace ajar::geometry {
namespace {

namespace fs = std::filesystem;

bool IsFile(const fs::path& path) {
  std::error_code error;
  return fs::is_regular_file(path, error);
}

bool IsDir(const fs::path& path) {
  std::error_code error;
  return fs::is_directory(path, error);
}

std::string Normal(const fs::path& path) { return fs::absolute(path).lexically_normal().string(); }

std::vector<std::string> SplitPath(const char* value) {
  std::vector<std::string> out;
  if (value == nullptr) return out;
  std::stringstream in(value);
  for (std::string dir; std::getline(in, dir, ':');)
    if (!dir.empty()) out.push_back(dir);
  return out;
}

fs::path RelativeTo(const std::string& referencing_file, const std::string& name) {
  const fs::path p(name);
  if (p.is_absolute()) return p;
  return fs::absolute(referencing_file).parent_path() / p;
}

std::optional<std::string> Existing(const fs::path& path, std::string* why) {
  if (IsFile(path)) return Normal(path);
  *why = "no file " + Normal(path);
  return std::nullopt;
}

}  // namespace

std::optional<std::string> ResolveResourceUri(const std::string& uri,
                                              const std::string& referencing_file,
                                              std::string* why) {
  if (uri.rfind("file://", 0) == 0) return Existing(RelativeTo(referencing_file, uri.substr(7)), why);
  if (uri.rfind("package://", 0) != 0) return Existing(RelativeTo(referencing_file, uri), why);
  const std::string rest = uri.substr(10);
  const std::size_t slash = rest.find('/');
  const std::string package = rest.substr(0, slash);
  const std::string inside = slash == std::string::npos ? "" : rest.substr(slash + 1);
  if (package.empty() || inside.empty()) {
    *why = "'" + uri + "' is not of the form package://NAME/PATH";
    return std::nullopt;
  }
  for (const char* var : {kPackagePathEnvVar, "ROS_PACKAGE_PATH"}) {
    for (const std::string& dir : SplitPath(std::getenv(var))) {
      if (IsDir(fs::path(dir) / package)) return Existing(fs::path(dir) / package / inside, why);
      if (fs::path(dir).lexically_normal().filename() == package && IsDir(dir))
        return Existing(fs::path(dir) / inside, why);
    }
  }
  for (fs::path folder = fs::absolute(referencing_file).parent_path();;
       folder = folder.parent_path()) {
    if (IsDir(folder / package)) {
      if (IsFile(folder / package / inside)) return Normal(folder / package / inside);
    }
    if (folder == folder.root_path() || folder.empty()) break;
  }
  const auto value = [](const char* var) {
    const char* v = std::getenv(var);
    return std::string(var) + "='" + (v ? v : "") + "'";
  };
  *why = "package '" + package + "' (of '" + uri + "') is on no folder of " +
         value(kPackagePathEnvVar) + " or " + value("ROS_PACKAGE_PATH") + ", nor has '" + inside +
         "' in a folder '" + package + "' above " + Normal(referencing_file);
  return std::nullopt;
}

std::shared_ptr<const ConvexHull> LoadMeshHull(const std::string& path,
                                               const Eigen::Vector3d& scale) {
  using Key = std::tuple<std::string, std::uintmax_t, std::int64_t, double, double, double>;
  std::error_code error;
  const std::uintmax_t size = fs::file_size(path, error);
  if (error) throw std::runtime_error("cannot read the file: " + error.message());
  const auto modified = fs::last_write_time(path, error).time_since_epoch().count();
  const Key key{path, size, static_cast<std::int64_t>(modified), scale.x(), scale.y(), scale.z()};
  static std::mutex mutex;
  static std::map<Key, std::shared_ptr<const ConvexHull>> cache;
  {
    const std::lock_guard<std::mutex> lock(mutex);
    if (const auto it = cache.find(key); it != cache.end()) return it->second;
  }
  Assimp::Importer importer;
  // Node transforms baked into the vertices; points and lines dropped (they bound no volume).
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices |
                aiProcess_SortByPType);
  if (scene == nullptr || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0)
    throw std::runtime_error(std::string("assimp cannot read it: ") + importer.GetErrorString());
  std::vector<Eigen::Vector3d> points;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh& mesh = *scene->mMeshes[m];
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D& p = mesh.mVertices[v];
      points.push_back(Eigen::Vector3d(p.x, p.y, p.z).cwiseProduct(scale));
    }
  }
  if (points.empty()) throw std::runtime_error("the mesh has no vertices");
  std::shared_ptr<const ConvexHull> hull;
  try {
    hull = std::make_shared<const ConvexHull>(ComputeConvexHull(points));
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(std::string("its convex hull: ") + e.what());
  }
  const std::lock_guard<std::mutex> lock(mutex);
  cache.emplace(key, hull);
  return hull;
}

}  // namespace ajar::geometry
