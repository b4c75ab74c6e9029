# A sampled vector signal (the known input u or the measured output y), stamped with the
# instant the sample was taken (ROS time). data has q entries for u, p entries for y.
std_msgs/Header header
float64[] data
