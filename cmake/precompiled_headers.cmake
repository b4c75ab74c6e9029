# Precompiled headers (CMake >= 3.16, gcc 9 on Noetic): Eigen/Dense, gtest, yaml-cpp and
# ros.h take ~6 of the ~19 s of CPU a sanitized unit test costs to compile (test_sampled_estimator.cpp:
# -fsyntax-only 6-7 s user, -O1 + ASan/UBSan 17-21 s), and the test command compiles ~40 of
# them, the core's ~55 files and the rostest nodes. Only external headers go in: the project's
# own must keep including what they use (a PCH would hide a missing #include).
# gcc uses a PCH only when the flags match, so each kind of target has its own: the core and
# the ROS library (PIC), the unit tests (one PCH for all: same flags), the rostest nodes.
option(RESET_UIO_PCH "Precompile the external headers (Eigen, yaml-cpp, gtest, ros.h)" ON)
set(RUIO_PCH_STD <algorithm> <cmath> <functional> <limits> <optional> <sstream> <string> <vector>)
set(RUIO_PCH_CORE <Eigen/Dense> <yaml-cpp/yaml.h> ${RUIO_PCH_STD})
set(RUIO_PCH_UNIT_TEST <gtest/gtest.h> <fstream> ${RUIO_PCH_CORE})
set(RUIO_PCH_ROS <ros/ros.h> ${RUIO_PCH_CORE})
set(RUIO_PCH_ROSTEST <gtest/gtest.h> ${RUIO_PCH_ROS})

# ruio_precompile(TARGET HEADERS...): TARGET compiles its own PCH of HEADERS.
function(ruio_precompile target)
  if(RESET_UIO_PCH AND NOT CMAKE_VERSION VERSION_LESS 3.16)
    target_precompile_headers(${target} PRIVATE ${ARGN})
  endif()
endfunction()

# ruio_share_precompiled(TARGET FIRST HEADERS...): the first target of a kind (FIRST unset)
# compiles the PCH, the next ones reuse it; FIRST is the caller's variable holding that target.
macro(ruio_share_precompiled target first)
  if(RESET_UIO_PCH AND NOT CMAKE_VERSION VERSION_LESS 3.16)
    if(${first})
      target_precompile_headers(${target} REUSE_FROM ${${first}})
    else()
      target_precompile_headers(${target} PRIVATE ${ARGN})
      set(${first} ${target})
    endif()
  endif()
endmacro()
