// ruio_design: the companion design tool. Subcommands live in cmd_*.cpp and register
// themselves (command.h); this file only dispatches and maps errors to exit codes.
#include <yaml-cpp/exceptions.h>

#include <csignal>
#include <iostream>

#include "cli_args.h"
#include "command.h"
#include "reset_uio/core/common/errors.h"

namespace reset_uio::tools {

std::vector<Command>& commandRegistry() {
  static std::vector<Command> registry;
  return registry;
}

namespace {

void printHelp(std::ostream& out) {
  out << "usage: ruio_design COMMAND [ARGS...]   (ruio_design COMMAND --help for details)\n\n"
         "Designs and checks Reset Unknown Input Observers (R-UIO).\n\ncommands:\n";
  for (const auto& command : commandRegistry())
    out << "  " << command.name << std::string(12 - std::min<size_t>(11, command.name.size()), ' ')
        << command.summary << "\n";
}

}  // namespace
}  // namespace reset_uio::tools

int main(int argc, char** argv) {
  using namespace reset_uio::tools;
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    printHelp(args.empty() ? std::cerr : std::cout);
    return args.empty() ? kBadArguments : kOk;
  }
  // A file-size limit (ulimit -f) then fails the write with EFBIG, which writeFileAtomically
  // reports (exit 4) after removing its temporary, instead of killing the tool mid-write.
  std::signal(SIGXFSZ, SIG_IGN);
  const std::string name = args[0];
  args.erase(args.begin());
  for (const auto& command : commandRegistry()) {
    if (command.name != name) continue;
    for (const auto& arg : args)
      if (arg == "--help" || arg == "-h") {
        std::cout << command.usage;
        return kOk;
      }
    try {
      return command.run(args);
    } catch (const UsageError& err) {
      std::cerr << "ruio_design " << name << ": " << err.what() << "\n\n" << command.usage;
      return kBadArguments;
    } catch (const reset_uio::Error& err) {
      const auto flag = command.flags.find(err.field());
      if (flag != command.flags.end()) {  // a flag's value is wrong: bad arguments
        std::cerr << "ruio_design " << name << ": error: " << flag->second << ": " << err.reason() << "\n";
        return kBadArguments;
      }
      std::cerr << "ruio_design " << name << ": error: " << err.what() << "\n";
      return err.kind() == reset_uio::ErrorKind::kIo ? kIoError : kBadModel;
    } catch (const YAML::BadFile& err) {
      std::cerr << "ruio_design " << name << ": error: " << err.what() << "\n";
      return kIoError;
    } catch (const YAML::Exception& err) {  // a file's content the readers did not foresee
      std::cerr << "ruio_design " << name << ": error: " << err.what() << "\n";
      return kBadModel;
    } catch (const std::exception& err) {
      std::cerr << "ruio_design " << name << ": error: " << err.what() << "\n";
      return kIoError;
    }
  }
  std::cerr << "ruio_design: unknown command '" << name << "'\n\n";
  printHelp(std::cerr);
  return kBadArguments;
}
