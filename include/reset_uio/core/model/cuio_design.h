#pragma once
// The parameters of a designed C-UIO (C-Obs), (UIO-Cond): what the observer, the config and
// the run time need of it. How they are designed (E, the gain K) is uio_design.h.
#include <string>
#include <vector>

#include "reset_uio/core/model/linear_system.h"

namespace reset_uio {

struct CuioDesign {
  Matrix E, M, N, G, L, K;
  Matrix Y;  // the free matrix the design used
  std::vector<std::string> warnings;  // numerical concerns of a design that was accepted
};

}  // namespace reset_uio
