#include "start_flags.h"

#include <string>

namespace reset_uio::tools {

const char* const kStartFlags[2] = {"xhat0", "slab-k"};

StartFlags startFromFlags(const CliArgs& cli) {
  StartFlags f;
  if (cli.has("xhat0")) {
    if (cli.get("xhat0", "") == toString(InitialEstimate::kFromOutput)) {
      f.mode = InitialEstimate::kFromOutput;
    } else {
      f.mode = InitialEstimate::kGiven;
      try {
        f.x_hat0 = *cli.getVector("xhat0");
      } catch (const UsageError& e) {
        throw UsageError(std::string(e.what()) + "; or --xhat0=from_output");
      }
    }
  }
  if (cli.has("slab-k")) {
    f.slab_k = cli.getDouble("slab-k", kDefaultSlabK);
    if (!(*f.slab_k >= 0.0)) throw UsageError("--slab-k must be a finite number >= 0");
  }
  return f;
}

}  // namespace reset_uio::tools
