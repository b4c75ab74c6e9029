#pragma once
// The fault-to-residual table (fault_sensitivity.h) as `ruio_design check` prints it (text,
// --json) and the design report shows it (Markdown): one row per fault direction.
#include <nlohmann/json.hpp>
#include <string>

#include "reset_uio/core/observer/observer_config.h"

namespace reset_uio::tools {

std::string faultTableText(const ObserverConfig& config);
std::string faultTableMarkdown(const ObserverConfig& config);
nlohmann::json faultTableJson(const ObserverConfig& config);  // [{name, dc_gain, ...}, ...]

}  // namespace reset_uio::tools
