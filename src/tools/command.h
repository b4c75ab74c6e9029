#pragma once
// ruio_design subcommands register themselves here (one file per subcommand), so adding
// a subcommand never touches main.cpp. Exit codes: 0 ok, 1 a check failed, 2 bad
// arguments, 3 bad model / infeasible design, 4 I/O error (ErrorKind::kIo).
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace reset_uio::tools {

enum ExitCode { kOk = 0, kCheckFailed = 1, kBadArguments = 2, kBadModel = 3, kIoError = 4 };

struct Command {
  std::string name;
  std::string summary;  // one line for `ruio_design --help`
  std::string usage;    // full text for `ruio_design NAME --help`
  std::function<int(const std::vector<std::string>& args)> run;
  // The core names its options ("t_end", "jobs"; errors.h); an error on one of these came
  // from the flag given here ("--t-end"): it is reported under the flag, exit code 2.
  std::map<std::string, std::string> flags = {};
};

std::vector<Command>& commandRegistry();

struct RegisterCommand {
  explicit RegisterCommand(Command command) { commandRegistry().push_back(std::move(command)); }
};

}  // namespace reset_uio::tools
