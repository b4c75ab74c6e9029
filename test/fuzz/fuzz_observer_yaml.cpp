// libFuzzer target: bytes → YAML::Load → parseObserverConfig (config_io.h); a parsed config
// must also pass validate() (parseObserverConfig is documented to return only valid ones).
#include "fuzz_yaml_common.h"
#include "reset_uio/core/io/config_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return fuzzYaml(data, size, [](const YAML::Node& root) {
    const reset_uio::ObserverConfig cfg = reset_uio::parseObserverConfig(root);
    cfg.validate();
    // Round trip: what we write must parse back.
    reset_uio::parseObserverConfig(YAML::Load(reset_uio::observerConfigToYaml(cfg)));
  });
}
