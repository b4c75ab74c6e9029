#pragma once
// plant.yaml and observer.yaml (doc/design.md §5). Every error names the key and the shape.
//   plant.yaml:    A, B, C, D (lists of rows); uio: {Y, gain: {method: lqr, Q, R} | {K}};
//                  optional sections lmi:, monte_carlo: read by their own modules.
//   observer.yaml: plant: {A, B, C, D}; uio: {Y, E, M, N, G, L, K};
//                  reset: {P, F, A_R, lambda_f, lambda_j, tau_j, margin}; notes: {...}
// The observer file is loadable with <rosparam file=...> as the node's private params.
#include <yaml-cpp/yaml.h>

#include <string>

#include "reset_uio/core/observer_config.h"

namespace reset_uio {

struct PlantConfig {
  LinearSystem sys;
  Matrix Y;
  GainSpec gain;
  YAML::Node root;   // the whole file, for the lmi: and monte_carlo: sections
};

PlantConfig parsePlantConfig(const YAML::Node& root);
PlantConfig loadPlantConfig(const std::string& path);

ObserverConfig parseObserverConfig(const YAML::Node& root);
ObserverConfig loadObserverConfig(const std::string& path);

std::string observerConfigToYaml(const ObserverConfig& config);
// Written to path.tmp then renamed: no partial file is ever left behind.
void writeObserverConfig(const ObserverConfig& config, const std::string& path);
void writeFileAtomically(const std::string& path, const std::string& text);

}  // namespace reset_uio
