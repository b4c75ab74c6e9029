#pragma once
// The test signals of u and v read from YAML (signal_generator.h has the types and their keys):
//   {type: sine, amplitude: [1], frequency: [0.5], phase: [0], offset: [0]}
// a scalar where a vector is expected is used for every entry; a null or absent node is 0.
#include <string>

#include <yaml-cpp/yaml.h>

#include "reset_uio/core/simulation/signal_generator.h"

namespace reset_uio {

// A signal of `size` entries. Error(kConfig) naming path/key on an unknown type, a missing
// key or a wrong size.
SignalGenerator parseSignalGenerator(const YAML::Node& node, const std::string& path, int size);

}  // namespace reset_uio
