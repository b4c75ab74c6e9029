#include "python_script.h"

#include <cstdlib>
#include <filesystem>

#include "child_process.h"

// Set by CMakeLists.txt: the source tree's scripts/.
#ifndef RUIO_SCRIPTS_DIR
#define RUIO_SCRIPTS_DIR ""
#endif

namespace reset_uio::tools {

namespace fs = std::filesystem;

namespace {
// The installed scripts sit beside the installed ruio_design (lib/reset_uio/, CMakeLists.txt):
// found from the running executable, so the install prefix is no compile-time constant and
// an install space moved elsewhere still finds them.
std::string executableDir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : exe.parent_path().string();
}
}  // namespace

std::string findScript(const std::string& file, const char* env_override, std::string* looked) {
  if (const char* env = env_override ? std::getenv(env_override) : nullptr; env && *env) {
    if (fs::is_regular_file(env)) return env;
    if (looked) *looked = std::string(env_override) + "=" + env + " (no such file)";
    return "";
  }
  std::string tried;
  for (const std::string& dir : {std::string(RUIO_SCRIPTS_DIR), executableDir()}) {
    if (dir.empty()) continue;
    const std::string path = dir + "/" + file;
    if (fs::is_regular_file(path)) return path;
    tried += (tried.empty() ? "" : ", ") + path;
  }
  if (looked) *looked = tried.empty() ? "no folder configured" : tried;
  return "";
}

std::string runPythonScript(const std::string& script, const std::vector<std::string>& args,
                            const std::string& log_path) {
  const char* env_python = std::getenv("RUIO_PYTHON");
  const std::string python = env_python && *env_python ? env_python : "python3";
  std::vector<std::string> argv = {python, script};
  argv.insert(argv.end(), args.begin(), args.end());
  const ChildResult c = runChild(argv, log_path);
  if (!c.started)
    return "cannot run " + python + " (" + c.error + "): install python3 and python3-matplotlib or set RUIO_PYTHON";
  if (c.ok()) return "";
  std::string why = lastLine(log_path);
  if (why.find("No module named") != std::string::npos)
    why += "; install python3-matplotlib and python3-numpy, or set RUIO_PYTHON to a python3 that has them";
  return script + (c.signal ? " killed by signal " + std::to_string(c.signal)
                            : " failed (exit " + std::to_string(c.exit_code) + ")") +
         (why.empty() ? "" : ": " + why) + " (log: " + log_path + ")";
}

}  // namespace reset_uio::tools
