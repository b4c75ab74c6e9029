#include "reset_uio/core/input/stamp_check.h"

#include <sstream>

namespace reset_uio {

std::optional<SampleRejection> checkStamp(double t, double now, double max_future) {
  // !(a <= b) so that NaN is refused too (process() would name it, but nothing may pass here).
  const bool beyond_range = !(t <= kMaxStampSeconds), ahead = !(t <= now + max_future);
  if (!beyond_range && !ahead) return std::nullopt;
  std::ostringstream out;
  out.precision(15);
  out << "stamp " << t << " s ";
  if (beyond_range)
    out << "is beyond the last time ros::Time can hold (" << kMaxStampSeconds << " s)";
  else
    out << "is more than max_future = " << max_future << " s ahead of ROS time " << now << " s"
        << (now == 0.0 ? " (ROS time 0: no /clock yet under /use_sim_time)" : "");
  return SampleRejection{RejectReason::kStampInFuture, out.str()};
}

}  // namespace reset_uio
