#include "reset_uio/core/number_text.h"

#include <cstdio>
#include <sstream>

namespace reset_uio {

std::string formatShort(double value) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.3g", value);
  return buf;
}

std::string formatFixed(double value, int decimals) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(decimals);
  out << value;
  return out.str();
}

}  // namespace reset_uio
