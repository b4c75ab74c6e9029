#pragma once
// The package's Python scripts (the pictures of design --report and of benchmark --report):
// where ruio_design finds them and how it runs them. A script is found in the source
// tree's scripts/, then beside the running ruio_design (the installed lib/reset_uio/), unless an environment variable
// names the file; it runs under python3 from PATH, or RUIO_PYTHON.
#include <string>
#include <vector>

namespace reset_uio::tools {

// The path of `file`, or "" (then *looked says where it looked). env_override: the name of
// an environment variable that, when set, is the path to use (RUIO_PLOT_DESIGN).
std::string findScript(const std::string& file, const char* env_override, std::string* looked = nullptr);

// Runs `python script args...`, stdout and stderr to log_path. "" when it exited 0, else
// the cause for a warning: the interpreter missing, or the exit/signal with the log's last
// line (a missing matplotlib or numpy says how to install them). Never throws.
std::string runPythonScript(const std::string& script, const std::vector<std::string>& args,
                            const std::string& log_path);

}  // namespace reset_uio::tools
