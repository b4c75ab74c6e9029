#pragma once
// plant.yaml and observer.yaml (doc/design.md §5). Every error names the key and the shape.
//   plant.yaml:    A, B, C, D (lists of rows); uio: {Y, gain: {method: lqr, Q, R} | {K}}
//                  (required; uio: {} = the defaults); optional sections lmi:, monte_carlo:
//                  read by their own modules, and sample_rate, noise_sigma.
//   observer.yaml: plant: {A, B, C, D}; uio: {Y, E, M, N, G, L, K};
//                  reset: {P, F, A_R, lambda_f, lambda_j, tau_j, margin}; notes: {...}
// The file loaders (load*) refuse unknown keys naming them (the tables are in config_io.cpp
// and design_options_io.cpp); parse* allow them unless told (UnknownKeys, yaml_fields.h)
// because the node reads the observer sections from a param tree shared with its own keys.
// The observer file is loadable with <rosparam file=...> as the node's private params.
#include <yaml-cpp/yaml.h>

#include <string>

#include "reset_uio/core/common/atomic_file.h"
#include "reset_uio/core/observer/observer_config.h"
#include "reset_uio/core/design/uio_design.h"
#include "reset_uio/core/io/yaml_fields.h"

namespace reset_uio {

// A, B, C, D of `node` (path "" = the top level), validated: what plant_sim_node needs.
LinearSystem parseLinearSystem(const YAML::Node& node, const std::string& path);

// The typed design input (uio_design.h); the lmi: and monte_carlo: sections and the sampling
// keys are parseDesignOptions' (design_options_io.h), from the same tree.
PlantConfig parsePlantConfig(const YAML::Node& root, UnknownKeys unknown = UnknownKeys::kAllow);
PlantConfig loadPlantConfig(const std::string& path);  // unknown keys rejected

ObserverConfig parseObserverConfig(const YAML::Node& root, UnknownKeys unknown = UnknownKeys::kAllow);
ObserverConfig loadObserverConfig(const std::string& path);  // unknown keys rejected

std::string observerConfigToYaml(const ObserverConfig& config);
// Validated, then written atomically (atomic_file.h): no partial file is ever left behind.
void writeObserverConfig(const ObserverConfig& config, const std::string& path);

}  // namespace reset_uio
