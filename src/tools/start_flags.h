#pragma once
// --xhat0=from_output|X1,..,Xn and --slab-k=K: how the observer starts (output_initialization.h),
// shared by simulate, evaluate, design and replay. Absent flags leave the caller's default.
// A malformed value throws UsageError naming the flag (exit code 2).
#include <optional>

#include "cli_args.h"
#include "reset_uio/core/observer/output_initialization.h"

namespace reset_uio::tools {

struct StartFlags {
  std::optional<InitialEstimate> mode;  // set by --xhat0
  Eigen::VectorXd x_hat0;               // --xhat0=X1,..,Xn (mode given)
  std::optional<double> slab_k;         // --slab-k
};

StartFlags startFromFlags(const CliArgs& cli);
extern const char* const kStartFlags[2];  // the value flags above, for CliArgs

}  // namespace reset_uio::tools
