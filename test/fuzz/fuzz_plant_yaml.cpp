// libFuzzer target: bytes → YAML::Load → parsePlantConfig (config_io.h).
#include "fuzz_yaml_common.h"
#include "reset_uio/core/io/config_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return fuzzYaml(data, size, [](const YAML::Node& root) {
    const reset_uio::PlantConfig cfg = reset_uio::parsePlantConfig(root);
    cfg.sys.validate();
  });
}
