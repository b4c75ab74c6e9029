<?xml version="1.0"?>
<package format="3">
  <name>reset_uio</name>
  <version>0.1.0</version>
  <description>
    Reset Unknown Input Observer (R-UIO) for linear systems with unknown inputs:
    C-UIO design, Theorem 1 LMI design on CSDP, vertex-trajectory reset supervision
    (Theorems 2-3), an offline design tool and a roscpp estimator node.
  </description>
  <maintainer email="maintainers@reset-uio.dev">reset_uio maintainers</maintainer>
  <license>BSD-3-Clause</license>
  <author>reset_uio developers</author>

  <buildtool_depend>catkin</buildtool_depend>

  <build_depend>message_generation</build_depend>
  <build_depend>eigen</build_depend>
  <build_depend>yaml-cpp</build_depend>
  <build_depend>boost</build_depend>
  <build_depend>libceres-dev</build_depend>
  <build_depend>libsdp-dev</build_depend>
  <build_depend>libslicot-dev</build_depend>
  <build_depend>nlohmann-json3-dev</build_depend>
  <build_export_depend>eigen</build_export_depend>

  <depend>roscpp</depend>
  <depend>std_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>diagnostic_msgs</depend>
  <depend>diagnostic_updater</depend>
  <depend>dynamic_reconfigure</depend>
  <depend>tf2_ros</depend>

  <exec_depend>message_runtime</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>

  <test_depend>rostest</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>rosunit</test_depend>
</package>
