# The residual detector's state at each y sample (latched on ~fault): ||r||, r = y - C x_hat
# of the R-UIO, against the threshold (residual_detector.h), the alarm raised after
# residual_hold_time s above it and cleared after as long below (hysteresis).
#   rqt_plot /reset_uio/fault/residual_norm /reset_uio/fault/threshold
std_msgs/Header header   # stamp = the y sample
bool active              # the alarm is on
float64 since            # ROS time (s) the alarm rose; 0 while it never did
float64 residual_norm    # ||r|| at the stamp
float64 threshold        # the alarm's radius along r at the stamp (b + tau with a given
                         # residual_threshold; the auto ellipsoid's, residual_detector.h); 0 if not judged
float64 bound            # the certified non-fault part: max_i ||C e_vi|| + sampling term
bool judged              # the sample was compared (false with noise_sigma auto until sigma is known)
uint32 alarm_count       # alarms raised since the node started
