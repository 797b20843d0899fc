#include "suite_inputs.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <regex>
#include <set>
#include <sstream>

#include "ajar/controller/config_error.h"
#include "ajar/config/yaml_reader.h"
#include "ajar/geometry/mesh.h"
#include "suite.h"

namespace ajar::bench {
namespace {

namespace fs = std::filesystem;

std::string Extension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

bool IsInputExtension(const std::string& ext) {
  static const std::set<std::string> kinds = {".yaml", ".yml", ".urdf", ".srdf", ".xacro",
                                              ".stl",  ".obj", ".dae",  ".ply"};
  return kinds.count(ext) != 0;
}

bool IsFile(const std::string& path) {
  std::error_code error;
  return fs::is_regular_file(path, error);
}

// The file `name` (as written in `from`) names, if it is an input file that exists. A
// `package://` or `file://` name is resolved as the URDF readers resolve it
// (geometry::ResolveResourceUri: AJAR_PACKAGE_PATH, ROS_PACKAGE_PATH, then the folders above
// `from`), so the hash covers the very mesh an episode loads.
std::optional<std::string> Named(const std::string& from, const std::string& name) {
  const bool uri = name.rfind("package://", 0) == 0 || name.rfind("file://", 0) == 0;
  if (name.empty() || name.size() > 4096 || !IsInputExtension(Extension(name))) return std::nullopt;
  if (uri) {
    std::string why;
    return geometry::ResolveResourceUri(name, from, &why);
  }
  const std::string path = config::ResolvePath(from, name);
  if (!IsFile(path)) return std::nullopt;
  return fs::absolute(path).lexically_normal().string();
}

void YamlScalars(const YAML::Node& node, const std::function<void(const std::string&)>& each) {
  if (node.IsScalar()) each(node.Scalar());
  else if (node.IsSequence() || node.IsMap())
    for (auto it = node.begin(); it != node.end(); ++it) {
      if (node.IsMap()) YamlScalars(it->second, each);
      else YamlScalars(*it, each);
    }
}

// The files `path` (whose bytes are `bytes`) names.
std::vector<std::string> NamedFiles(const std::string& path, const std::string& bytes) {
  std::vector<std::string> out;
  const std::string ext = Extension(path);
  const auto add = [&](const std::string& name) {
    if (std::optional<std::string> file = Named(path, name)) out.push_back(*file);
  };
  if (ext == ".yaml" || ext == ".yml") {
    try {
      YamlScalars(YAML::Load(bytes), add);
    } catch (const YAML::Exception&) {
      // Not YAML after all: its reader says so when it reads it; it names no file here.
    }
  } else if (ext == ".urdf" || ext == ".srdf" || ext == ".xacro") {
    static const std::regex attribute(R"re(filename\s*=\s*["']([^"']*)["'])re");
    for (std::sregex_iterator it(bytes.begin(), bytes.end(), attribute), end; it != end; ++it)
      add((*it)[1].str());
  }
  return out;
}

std::string HexHash(const std::string& bytes) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(StableHash(bytes)));
  return text;
}

}  // namespace

std::string ReadFileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path, 0, ConfigProblem{"", "", "a readable file", "cannot open file"});
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<InputFile> CollectInputFiles(const std::vector<std::string>& roots) {
  std::vector<InputFile> out;
  std::set<std::string> seen;
  std::function<void(const std::string&)> visit = [&](const std::string& path) {
    if (!seen.insert(path).second) return;
    const std::string bytes = ReadFileBytes(path);
    out.push_back({path, HexHash(bytes)});
    for (const std::string& named : NamedFiles(path, bytes)) visit(named);
  };
  for (const std::string& root : roots) visit(fs::absolute(root).lexically_normal().string());
  return out;
}

std::vector<std::string> InputChanges(const std::vector<InputFile>& before,
                                      const std::vector<InputFile>& now) {
  std::vector<std::string> changes;
  const auto find = [](const std::vector<InputFile>& files, const std::string& path) {
    return std::find_if(files.begin(), files.end(),
                        [&path](const InputFile& f) { return f.path == path; });
  };
  for (const InputFile& f : before) {
    const auto it = find(now, f.path);
    if (it == now.end()) changes.push_back("gone: " + f.path);
    else if (it->hash != f.hash) changes.push_back("changed: " + f.path);
  }
  for (const InputFile& f : now)
    if (find(before, f.path) == before.end()) changes.push_back("new: " + f.path);
  return changes;
}

}  // namespace ajar::bench
