#include "reset_uio/core/input/arrival_stamp.h"

#include <algorithm>

namespace reset_uio {

double ArrivalStamps::stamp(double ros_now, double steady_now) {
  const bool went_back = anchored_ && ros_now < ros_anchor_;  // a new time line: start over
  if (!anchored_ || went_back || ros_now != ros_anchor_) {
    ros_anchor_ = ros_now;
    steady_anchor_ = steady_now;
  }
  double t = ros_anchor_ + std::max(0.0, steady_now - steady_anchor_);
  if (anchored_ && !went_back) t = std::max(t, last_ + kMinArrivalStep);
  anchored_ = true;
  last_ = t;
  return t;
}

}  // namespace reset_uio
