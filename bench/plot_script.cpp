#include "plot_script.h"

#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "cli_conventions.h"

extern char** environ;

namespace ajar::bench {

std::string RunPlotScript(const std::string& script, const std::vector<std::string>& args) {
  const char* override_python = std::getenv("AJAR_PYTHON");
  const std::string python =
      override_python != nullptr && *override_python != '\0' ? override_python : AJAR_PYTHON;
  const std::string path = std::string(AJAR_PLOT_DIR) + "/" + script;
  std::vector<std::string> words{python, path};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& word : words) argv.push_back(word.data());
  argv.push_back(nullptr);

  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, python.c_str(), nullptr, nullptr, argv.data(), environ);
  const std::string install = "install python3 and python3-matplotlib (scripts/install-deps.sh)";
  if (spawned != 0)
    return "cannot run the Python interpreter '" + python + "' (" + std::strerror(spawned) +
           "): " + install + ", or name an interpreter that has matplotlib in AJAR_PYTHON";
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR)
      return std::string("waiting for ") + path + " failed: " + std::strerror(errno);
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return "";
  if (WIFEXITED(status) && WEXITSTATUS(status) == kPlotScriptMissingMatplotlib)
    return "matplotlib is missing for '" + python + "': " + install;
  if (WIFEXITED(status))
    return path + " failed (exit status " + std::to_string(WEXITSTATUS(status)) + ")";
  return path + " was killed by signal " + std::to_string(WTERMSIG(status));
}

int DrawFigure(const std::string& command, const std::string& script, const std::string& csv_path,
               const std::string& png_path) {
  const std::string failure = RunPlotScript(script, {csv_path, png_path});
  if (!failure.empty()) {
    std::fprintf(stderr, "%s: %s; the data is in %s\n", command.c_str(), failure.c_str(),
                 csv_path.c_str());
    return kExitInputError;
  }
  std::printf("wrote %s and %s\n", csv_path.c_str(), png_path.c_str());
  return 0;
}

}  // namespace ajar::bench
