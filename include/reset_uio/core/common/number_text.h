#pragma once
// Numbers in messages and reports, written the same way everywhere.
#include <string>

namespace reset_uio {

std::string formatShort(double value);                // printf "%.3g": 1.23e-07, 0.5
std::string formatFixed(double value, int decimals);  // fixed point: formatFixed(2.5, 2) = "2.50"
std::string formatRoundTrip(double value);            // the shortest "%.Ng" that reads back exactly: 0.1, 1e-300

}  // namespace reset_uio
