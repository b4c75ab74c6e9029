# 3.16: Ubuntu 20.04's (Noetic). Nothing newer is used: doc/install.md, "Supported platforms".
cmake_minimum_required(VERSION 3.13)
project(reset_uio)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

option(RUIO_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
# ./scripts/ruio test builds the unit gtests once, sanitized (scripts/sanitize_tests.sh), and
# turns them off in the Release workspace, which then builds the nodes and rostests only.
option(RESET_UIO_UNIT_TESTS "Build the unit gtests of test/unit in this workspace" ON)
# The Google Benchmark binaries and bench nodes (bench/): ./scripts/ruio bench turns them on.
option(RESET_UIO_BUILD_BENCHMARKS "Build the benchmarks and the bench nodes of bench/" OFF)
if(RUIO_SANITIZE)
  # UBSan without its vptr, alignment and null checks: they are on every Eigen access and
  # double the compile time (lmi_design.cpp at -O1: 56 s -> 29 s); ASan reports a null
  # dereference itself (SEGV), and x86 has no alignment faults beyond ASan's reach.
  set(RUIO_SANITIZE_FLAGS -fsanitize=address,undefined -fno-sanitize=vptr,alignment,null
      -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_compile_options(${RUIO_SANITIZE_FLAGS})
  add_link_options(${RUIO_SANITIZE_FLAGS})
endif()

set(RUIO_CATKIN_DEPS
  diagnostic_msgs diagnostic_updater dynamic_reconfigure geometry_msgs message_generation
  nav_msgs nodelet pluginlib rosgraph_msgs roscpp sensor_msgs std_msgs tf2 tf2_ros visualization_msgs)
find_package(catkin REQUIRED COMPONENTS ${RUIO_CATKIN_DEPS})

find_package(Eigen3 REQUIRED)
find_package(Boost REQUIRED)  # header-only: boost::math::tools::toms748_solve (event_location.cpp)
find_package(Threads REQUIRED)
# Ceres 1.14 (Ubuntu 20.04) names its target `ceres`, 2.x `Ceres::ceres`: ${CERES_LIBRARIES}
# is the right one in both.
find_package(Ceres REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(YAMLCPP REQUIRED IMPORTED_TARGET yaml-cpp)
include(cmake/external.cmake)

add_message_files(DIRECTORY msg)
add_service_files(DIRECTORY srv)
generate_messages(DEPENDENCIES std_msgs)
generate_dynamic_reconfigure_options(cfg/ResetUIO.cfg)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES reset_uio_core reset_uio_ros
  CATKIN_DEPENDS diagnostic_msgs diagnostic_updater dynamic_reconfigure geometry_msgs
                 message_runtime nav_msgs nodelet pluginlib rosgraph_msgs roscpp sensor_msgs
                 std_msgs tf2 tf2_ros
                 visualization_msgs
  DEPENDS EIGEN3)

# Include dirs per target, none for the whole folder: the core sees only its own headers and
# its libraries' (imported targets), the ROS layer catkin's as well (ruio_use_ros below).

# --- core: ROS-free maths (Eigen, CSDP/DSDP, SLICOT, Ceres, yaml-cpp, Boost.Math) ----------------
# The core lives in rooms by concept (src/core/<room>/, src/core/<room>/README.md says what each
# holds; scripts/check_layers.py keeps their includes going downward only). Public headers:
# include/reset_uio/core/<room>/ (installed); internal ones (used by the core and its tests
# only): src/core/<room>/, reached as "core/<room>/x.h" through the private include dir src/.
file(GLOB_RECURSE RUIO_CORE_SOURCES CONFIGURE_DEPENDS src/core/*.cpp)
list(REMOVE_ITEM RUIO_CORE_SOURCES ${RUIO_SDP_UNBUILT_SOURCES})  # RESET_UIO_SDP (cmake/external.cmake)
add_library(reset_uio_core ${RUIO_CORE_SOURCES})
include(cmake/precompiled_headers.cmake)
ruio_precompile(reset_uio_core ${RUIO_PCH_CORE})
# generate_messages() and generate_dynamic_reconfigure_options() put devel/include (generated
# ROS headers, and the workspace's other packages) on every target of this folder: not here.
set_property(TARGET reset_uio_core PROPERTY INCLUDE_DIRECTORIES "")
target_include_directories(reset_uio_core PUBLIC ${PROJECT_SOURCE_DIR}/include
                                          PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_include_directories(reset_uio_core SYSTEM PRIVATE ${RUIO_SDP_INCLUDE_DIRS} ${CERES_INCLUDE_DIRS})
set_source_files_properties(src/core/numerics/sdp.cpp PROPERTIES COMPILE_DEFINITIONS "${RUIO_SDP_DEFINITIONS}")
include(cmake/ros_free_core.cmake)
ruio_forbid_ros_headers(reset_uio_core ${EIGEN3_INCLUDE_DIRS} ${YAMLCPP_INCLUDE_DIRS}
                        ${Boost_INCLUDE_DIRS} ${RUIO_SDP_INCLUDE_DIRS})
target_link_libraries(reset_uio_core
  PUBLIC Eigen3::Eigen Boost::boost PkgConfig::YAMLCPP Threads::Threads
  PRIVATE ${CERES_LIBRARIES} ${RUIO_SDP_LIBRARIES} ${RUIO_SLICOT_LIBRARIES})  # Ceres: gain_optimizer.cpp only

# --- ROS wrapper library and nodes ---------------------------------------------------
# A target of the ROS layer (the library, nodes, ROS tests and benches): catkin's headers and
# libraries, the core, the extra libraries given, and this package's generated headers first.
# A macro, not a function: catkin_lint reads into macros only.
macro(ruio_use_ros target)
  add_dependencies(${target} ${PROJECT_NAME}_generate_messages_cpp ${PROJECT_NAME}_gencfg)
  target_include_directories(${target} PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(${target} ${ARGN} reset_uio_core ${catkin_LIBRARIES})
endmacro()

file(GLOB RUIO_ROS_SOURCES CONFIGURE_DEPENDS src/ros/*.cpp)
# The nodelet plugin is a library of its own, loaded by the manager (pluginlib): linked into
# reset_uio_ros, every node would carry the plugin registration.
set(RUIO_NODELET_SOURCE ${PROJECT_SOURCE_DIR}/src/ros/reset_uio_nodelet.cpp)
list(REMOVE_ITEM RUIO_ROS_SOURCES ${RUIO_NODELET_SOURCE})
if(RUIO_ROS_SOURCES)
  add_library(reset_uio_ros ${RUIO_ROS_SOURCES})
  ruio_use_ros(reset_uio_ros)
  ruio_precompile(reset_uio_ros ${RUIO_PCH_ROS})
else()
  add_library(reset_uio_ros INTERFACE)
endif()

# One executable per src/nodes/NAME_main.cpp, named NAME (src/ros/NAME.cpp is its class).
file(GLOB RUIO_NODE_SOURCES CONFIGURE_DEPENDS src/nodes/*_main.cpp)
foreach(node_src ${RUIO_NODE_SOURCES})
  get_filename_component(node_name ${node_src} NAME_WE)
  string(REGEX REPLACE "_main$" "" node_name ${node_name})
  add_executable(${node_name} ${node_src})
  ruio_use_ros(${node_name} reset_uio_ros)
  install(TARGETS ${node_name} RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endforeach()

# reset_uio/ResetUioNodelet: the node's class ResetUioNode (reset_uio_ros) as a nodelet.
add_library(reset_uio_nodelet SHARED ${RUIO_NODELET_SOURCE})
ruio_use_ros(reset_uio_nodelet reset_uio_ros)
install(TARGETS reset_uio_nodelet LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

# --- companion design tool -----------------------------------------------------------
file(GLOB RUIO_TOOL_SOURCES CONFIGURE_DEPENDS src/tools/*.cpp)
add_executable(ruio_design ${RUIO_TOOL_SOURCES})
target_link_libraries(ruio_design reset_uio_core)
ruio_precompile(ruio_design ${RUIO_PCH_CORE})
# Where `design --report` and `benchmark --report` find their plotting scripts: the source
# tree, then beside the executable, as installed (python_script.h; no install prefix in the
# flags, so `catkin_make install` into another prefix recompiles nothing: scripts/install_check.sh).
target_compile_definitions(ruio_design PRIVATE RUIO_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts")

install(TARGETS reset_uio_core reset_uio_ros ruio_design
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
# The public headers only (include/reset_uio/{core/<room>,ros}/); the core's internal ones stay in src/core.
install(DIRECTORY include/reset_uio/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY launch config rviz DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
# The plotting scripts of `ruio_design design/benchmark --report` and of `simulate` CSVs, beside
# ruio_design (python_script.h). The repo's shell scripts (scripts/ruio, demo.sh, the studies,
# rviz_screenshot.sh, install_check.sh, bench/) build and read the source tree: not installed
# (so catkin_lint's "executable but not installed" is silenced for them, on purpose).
# scripts/install_check.sh checks the install space in the test command.
#catkin_lint: ignore uninstalled_script
catkin_install_python(PROGRAMS scripts/plot_run.py scripts/plot_design.py scripts/plot_benchmark.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# --- tests and benchmarks ------------------------------------------------------------
if(CATKIN_ENABLE_TESTING)
  include(cmake/tests.cmake)
endif()
if(RESET_UIO_BUILD_BENCHMARKS)
  include(cmake/bench.cmake)
  include(cmake/bench_ros.cmake)
endif()
