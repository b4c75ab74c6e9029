#include "fault_table.h"

#include <cstdio>
#include <sstream>

#include "output_format.h"
#include "reset_uio/core/diagnosis/fault_sensitivity.h"
#include "reset_uio/core/common/number_text.h"

namespace reset_uio::tools {

namespace {

const char* kWhat = "what the residual y - C x_hat of the C-UIO shows of a constant fault of unit size on u_j "
                    "(actuator) or y_j (sensor), at steady state";

}  // namespace

std::string faultTableText(const ObserverConfig& config) {
  std::ostringstream out;
  out << "Fault directions: " << kWhat << ".\n";
  out << "fault    DC gain norm  residual        DC gain\n";
  for (const FaultDirection& d : faultSensitivity(config)) {
    char line[64];
    std::snprintf(line, sizeof(line), "%-8s %12.4g  %-15s ", d.name.c_str(), d.dc_gain_norm, toString(d.visibility));
    out << line << vectorText(d.dc_gain) << "\n";
  }
  return out.str();
}

std::string faultTableMarkdown(const ObserverConfig& config) {
  std::ostringstream md;
  md << "| fault direction | DC gain to r | ‖DC gain‖ | residual |\n|---|---|---|---|\n";
  for (const FaultDirection& d : faultSensitivity(config)) {
    md << "| " << d.name << " | " << vectorText(d.dc_gain) << " | " << formatShort(d.dc_gain_norm) << " | "
       << toString(d.visibility) << " |\n";
  }
  md << "\n*Per fault direction, " << kWhat << " (fault_sensitivity.h, doc/fdi.md): \"transient only\" is seen "
     << "while N's transient lasts, then r returns to 0; \"not detectable\" never moves r.*\n";
  return md.str();
}

nlohmann::json faultTableJson(const ObserverConfig& config) {
  nlohmann::json rows = nlohmann::json::array();
  for (const FaultDirection& d : faultSensitivity(config))
    rows.push_back({{"name", d.name}, {"kind", d.kind == FaultKind::kActuator ? "actuator" : "sensor"},
                    {"dc_gain", toJson(d.dc_gain)}, {"dc_gain_norm", d.dc_gain_norm},
                    {"visibility", toString(d.visibility)}});
  return rows;
}

}  // namespace reset_uio::tools
