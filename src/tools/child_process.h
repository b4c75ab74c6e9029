#pragma once
// Runs a helper program (the report's plotting script) and waits for it, its stdout and
// stderr to a log file, stdin from /dev/null. No shell: arguments are passed as they are.
#include <string>
#include <vector>

namespace reset_uio::tools {

struct ChildResult {
  bool started = false;  // false: the program could not be run (not found, not executable)
  std::string error;     // why not started (strerror)
  int exit_code = -1;    // its exit status, -1 when killed by a signal
  int signal = 0;        // the signal that ended it, 0 if it exited
  bool ok() const { return started && exit_code == 0; }
};

// argv[0] is looked up on PATH (as execvp does). Never throws.
ChildResult runChild(const std::vector<std::string>& argv, const std::string& log_path);

// The last non-empty line of a text file ("" if none): a Python traceback's cause.
std::string lastLine(const std::string& path);

}  // namespace reset_uio::tools
