#pragma once
// The paper's simulation example, shared by the unit tests.
#include <string>

#include "reset_uio/core/config_io.h"

namespace reset_uio::test {

inline std::string sourcePath(const std::string& relative) {
  return std::string(RUIO_SOURCE_DIR) + "/" + relative;
}
inline PlantConfig paperPlant() { return loadPlantConfig(sourcePath("config/paper_example_plant.yaml")); }
inline ObserverConfig paperObserver() {
  return loadObserverConfig(sourcePath("config/paper_example_observer.yaml"));
}
inline Matrix rows(std::initializer_list<std::initializer_list<double>> r) {
  Matrix M(static_cast<long>(r.size()), static_cast<long>(r.begin()->size()));
  long i = 0;
  for (const auto& row : r) {
    long j = 0;
    for (double v : row) M(i, j++) = v;
    ++i;
  }
  return M;
}

}  // namespace reset_uio::test
