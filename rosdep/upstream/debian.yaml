# Subset of Debian's rosdep file /usr/share/python3-rosdep2/debian.yaml (package
# python3-rosdep2 0.22.1-7, Debian 12 bookworm; its sources list 10-debian.list loads it, tag
# `debian`, before upstream's): the same entries, re-serialised, for the ROS packages of
# reset_uio's package.xml only. On Debian the ROS 1 packages are Debian's own (libroscpp-dev,
# ...); upstream's noetic/distribution.yaml releases for Ubuntu focal only. Used by
# rosdep/resolve_keys.py to resolve every key for debian:bookworm as a Debian user's rosdep does.
catkin:
  debian: [catkin, libgtest-dev, libgmock-dev]
diagnostic_msgs:
  debian: [libdiagnostic-msgs-dev, python3-diagnostic-msgs, ros-diagnostic-msgs]
diagnostic_updater:
  debian: [python3-diagnostic-updater, libdiagnostic-updater-dev]
dynamic_reconfigure:
  debian: [libdynamic-reconfigure-config-init-mutex-dev, python3-dynamic-reconfigure]
geometry_msgs:
  debian: [libgeometry-msgs-dev, python3-geometry-msgs, ros-geometry-msgs]
message_generation:
  debian: [ros-message-generation]
message_runtime:
  debian: [ros-message-runtime]
nav_msgs:
  debian: [libnav-msgs-dev, python3-nav-msgs, ros-nav-msgs]
nodelet:
  debian: [libnodelet-dev, libnodeletlib-dev, python3-nodelet]
pluginlib:
  debian: [pluginlib-dev]
rosbag:
  debian: [librosbag-dev, python3-rosbag]
roscpp:
  debian: [libroscpp-dev, libroscpp-core-dev]
rosgraph_msgs:
  debian: [libros-rosgraph-msgs-dev, python3-rosgraph-msgs, ros-rosgraph-msgs]
rostest:
  debian: [librostest-dev, python3-rostest]
rosunit:
  debian: [python3-rosunit]
rviz:
  debian: [rviz, librviz-dev]
sensor_msgs:
  debian: [libsensor-msgs-dev, python3-sensor-msgs, ros-sensor-msgs]
std_msgs:
  debian: [libstd-msgs-dev, python3-std-msgs, ros-std-msgs]
tf2:
  debian: [libtf2-dev, python3-tf2]
tf2_ros:
  debian: [libtf2-ros-dev, python3-tf2-ros]
visualization_msgs:
  debian: [libvisualization-msgs-dev, python3-visualization-msgs, ros-visualization-msgs]
