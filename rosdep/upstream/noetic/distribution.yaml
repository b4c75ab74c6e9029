%YAML 1.1
# Subset of the upstream rosdistro file noetic/distribution.yaml (github.com/ros/rosdistro,
# as of late 2026): the same entries, re-serialised, for reset_uio's package.xml keys only, so
# that the test command's catkin_lint and key resolution (rosdep/catkin_lint.sh,
# rosdep/resolve_keys.py) run with no network.
# reset_uio's own rules, for the keys upstream lacks, are in rosdep/reset_uio.yaml.
---
release_platforms:
  ubuntu:
  - focal
repositories:
  catkin:
    release:
      tags:
        release: release/noetic/{package}/{version}
      url: https://github.com/ros-gbp/catkin-release.git
      version: 0.8.12-1
  common_msgs:
    release:
      packages:
      - actionlib_msgs
      - common_msgs
      - diagnostic_msgs
      - geometry_msgs
      - nav_msgs
      - sensor_msgs
      - shape_msgs
      - stereo_msgs
      - trajectory_msgs
      - visualization_msgs
      tags:
        release: release/noetic/{package}/{version}
      url: https://github.com/ros-gbp/common_msgs-release.git
      version: 1.13.2-1
  diagnostics:
    release:
      packages:
      - diagnostic_aggregator
      - diagnostic_analysis
      - diagnostic_common_diagnostics
      - diagnostic_updater
      - diagnostics
      - rosdiagnostic
      - self_test
      - test_diagnostic_aggregator
      tags:
        release: release/noetic/{package}/{version}
      url: https://github.com/ros-gbp/diagnostics-release.git
      version: 1.12.1-1
  dynamic_reconfigure:
    release:
      tags:
        release: release/noetic/{package}/{version}
      url: https://github.com/ros-gbp/dynamic_reconfigure-release.git
      version: 1.7.6-1
  geometry2:
    release:
      packages:
      - geometry2
      - tf2
      - tf2_bullet
      - tf2_eigen
      - tf2_geometry_msgs
      - tf2_kdl
      - tf2_msgs
      - tf2_py
      - tf2_ros
      - tf2_sensor_msgs
      - tf2_tools
      tags:
        release: release/noetic/{package}/{version}
      url: https://github.com/ros-gbp/geometry2-release.git
      version: 0.7.10-1
  message_generation:
    release:
      tags:
        release: release/noetic/{package}/{version}
      url: https://github.com/ros-gbp/message_generation-release.git
      version: 0.4.1-1
  message_runtime:
    release:
      tags:
        release: release/noetic/{package}/{version}
      url: https://github.com/ros-gbp/message_runtime-release.git
      version: 0.4.13-1
  nodelet_core:
    release:
      packages:
      - nodelet
      - nodelet_core
      - nodelet_topic_tools
      tags:
        release: release/noetic/{package}/{version}
      url: https://github.com/ros-gbp/nodelet_core-release.git
      version: 1.11.2-1
  pluginlib:
    release:
      tags:
        release: release/noetic/{package}/{version}
      url: https://github.com/ros-gbp/pluginlib-release.git
      version: 1.13.2-1
  ros:
    release:
      packages:
      - mk
      - ros
      - rosbash
      - rosboost_cfg
      - rosbuild
      - rosclean
      - roscreate
      - roslang
      - roslib
      - rosmake
      - rosunit
      tags:
        release: release/noetic/{package}/{version}
      url: https://github.com/ros-gbp/ros-release.git
      version: 1.15.10-1
  ros_comm:
    release:
      packages:
      - message_filters
      - ros_comm
      - rosbag
      - rosbag_storage
      - roscpp
      - rosgraph
      - roslaunch
      - roslz4
      - rosmaster
      - rosmsg
      - rosnode
      - rosout
      - rosparam
      - rospy
      - rosservice
      - rostest
      - rostopic
      - roswtf
      - topic_tools
      - xmlrpcpp
      tags:
        release: release/noetic/{package}/{version}
      url: https://github.com/ros-gbp/ros_comm-release.git
      version: 1.17.4-1
  ros_comm_msgs:
    release:
      packages:
      - rosgraph_msgs
      - std_srvs
      tags:
        release: release/noetic/{package}/{version}
      url: https://github.com/ros-gbp/ros_comm_msgs-release.git
      version: 1.11.4-1
  rviz:
    release:
      tags:
        release: release/noetic/{package}/{version}
      url: https://github.com/ros-gbp/rviz-release.git
      version: 1.14.26-1
  std_msgs:
    release:
      tags:
        release: release/noetic/{package}/{version}
      url: https://github.com/ros-gbp/std_msgs-release.git
      version: 0.5.14-1
type: distribution
version: 2
