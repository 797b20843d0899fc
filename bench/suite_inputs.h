#pragma once
// The files a suite's episodes read, for the suite's hash (bench/suites/README.md, "Episodes,
// seeds and shards") and for naming the one that changed when `ajar bench --resume` refuses a
// file: the worlds, their scenes, parameter and fault files, the robots' and mechanisms' URDFs,
// their side files, the meshes and SRDFs a URDF or a YAML file names, the ranges files.
#include <string>
#include <vector>

namespace ajar::bench {

/// One file an episode reads and its bytes' hash.
struct InputFile {
  std::string path;  ///< absolute, lexically normal
  std::string hash;  ///< 16 hex digits of StableHash(bytes)
};

/// The bytes of the file `path`; throws ConfigError naming it when it cannot be read.
std::string ReadFileBytes(const std::string& path);

/// The files `roots` name and every file they name in turn, each once, in the order met (roots
/// first, then depth first): a YAML file names a file by any scalar that, resolved against the
/// YAML file's folder, is a regular file with a model's or a data file's extension (.yaml, .yml,
/// .urdf, .srdf, .xacro, .stl, .obj, .dae, .ply); a URDF or SRDF by a `filename="..."` attribute
/// (resolved the same way; `file://` as a path after the prefix, `package://P/...` below the
/// naming file's folder or the first folder above it that holds it). A root that
/// cannot be read throws ConfigError; a file named inside another that does not exist is no input
/// (the reader that needs it says so when it reads it).
std::vector<InputFile> CollectInputFiles(const std::vector<std::string>& roots);

/// The files of `before` that differ in `now`: "changed: P", "gone: P" (in `before`, not in
/// `now`), "new: P" (in `now` only), in `before`'s order, then the new ones.
std::vector<std::string> InputChanges(const std::vector<InputFile>& before,
                                      const std::vector<InputFile>& now);

}  // namespace ajar::bench
