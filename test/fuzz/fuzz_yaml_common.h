#pragma once
// Shared harness of the YAML fuzzers: bytes → YAML::Load → a parser. The documented
// failures are reset_uio::Error and YAML::Exception; anything else escaping (another
// exception type, a crash, a sanitizer report, a hang) is a bug and aborts the run.
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "reset_uio/core/common/errors.h"

template <class Parse>
int fuzzYaml(const uint8_t* data, size_t size, Parse parse) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const YAML::Node root = YAML::Load(text);
    parse(root);
  } catch (const reset_uio::Error&) {
  } catch (const YAML::Exception&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "undocumented exception escaped the parser: %s\n", e.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "non-std exception escaped the parser\n");
    std::abort();
  }
  return 0;
}
