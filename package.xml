<?xml version="1.0"?>
<package format="3">
  <name>reset_uio</name>
  <version>0.1.0</version>
  <description>
    Reset Unknown Input Observer (R-UIO) for linear systems with unknown inputs:
    C-UIO design, Theorem 1 LMI design on CSDP or DSDP, vertex-trajectory reset supervision
    (Theorems 2-3), an offline design tool and a roscpp estimator node.
  </description>
  <maintainer email="maintainers@reset-uio.dev">reset_uio maintainers</maintainer>
  <license>BSD-3-Clause</license>
  <author>reset_uio developers</author>

  <buildtool_depend>catkin</buildtool_depend>

  <!-- Linked at run time, or in public headers: both build and run (and export). -->
  <build_depend>message_generation</build_depend>
  <build_export_depend>message_runtime</build_export_depend>
  <exec_depend>message_runtime</exec_depend>
  <!-- Header-only, and in the public headers (include/reset_uio/core). -->
  <build_depend>eigen</build_depend>
  <build_export_depend>eigen</build_export_depend>
  <!-- Linked by reset_uio_core, and included by its public headers (config_io.h, ...). -->
  <depend>yaml-cpp</depend>
  <!-- Header-only Boost.Math, in src/core only. -->
  <build_depend>boost</build_depend>
  <!-- Linked by reset_uio_core: Ceres (gain optimiser) with glog (Ceres's logging, linked
       through it), CSDP and DSDP (the two SDP solvers of the Theorem 1 LMIs, CMake
       RESET_UIO_SDP=auto builds those found; Ubuntu 20.04 ships DSDP only, so libsdp-dev's
       rule there installs nothing, doc/install.md "rosdep"),
       SLICOT (CARE/Lyapunov), BLAS/LAPACK under them.
       libsdp-dev, libdsdp-dev and libslicot-dev: rosdep/reset_uio.yaml (no upstream rule). -->
  <depend>libceres-dev</depend>
  <depend>libgoogle-glog-dev</depend>
  <depend>libsdp-dev</depend>
  <depend>libdsdp-dev</depend>
  <depend>libslicot-dev</depend>
  <depend>liblapack-dev</depend>
  <depend>libblas-dev</depend>
  <!-- libgfortran.so for the link line (SLICOT is Fortran); libslicot's own package pulls
       the run-time libgfortran in. -->
  <build_depend>gfortran</build_depend>
  <!-- Header-only JSON output of ruio_design (src/tools). -->
  <build_depend>nlohmann-json-dev</build_depend>

  <depend>roscpp</depend>
  <depend>std_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>geometry_msgs</depend>
  <!-- y_sources / u_sources from nav_msgs/Odometry, sensor_msgs/JointState and Imu
       (input_sources.h; message_fields.h is a public header). -->
  <depend>nav_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>diagnostic_msgs</depend>
  <depend>diagnostic_updater</depend>
  <depend>dynamic_reconfigure</depend>
  <depend>tf2</depend>  <!-- tf2::Matrix3x3::getRPY: quaternion fields (message_fields.cpp) -->
  <depend>tf2_ros</depend>
  <!-- reset_uio/ResetUioNodelet (nodelet_plugins.xml) -->
  <depend>nodelet</depend>
  <depend>pluginlib</depend>

  <exec_depend>rosbag</exec_depend>
  <!-- rviz:=true of paper_example.launch. -->
  <exec_depend>rviz</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>

  <test_depend>rostest</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>rosunit</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
