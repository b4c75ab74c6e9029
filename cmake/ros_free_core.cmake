# The core (src/core, include/reset_uio/core) is ROS-free, and its build makes sure of it.
# Its own include dirs keep /opt/ros/<distro>/include and the workspace's devel/include out;
# but Debian installs ROS's headers in /usr/include beside Eigen, yaml-cpp and Ceres, where no
# include dir can hide them. So the core also searches, first, a shadow folder holding one
# #error header for each header of every ROS package found (and of ros/, roscpp's folder) in
# the dirs it searches (the compiler's own and the ones given after the target):
# `#include <ros/ros.h>` in the core, directly or through another header, fails to compile.
function(ruio_forbid_ros_headers target)
  set(searched ${ARGN} ${CMAKE_CXX_IMPLICIT_INCLUDE_DIRECTORIES})
  set(shadow ${CMAKE_CURRENT_BINARY_DIR}/ros_free_core)
  set(packages ros)
  get_cmake_property(variables VARIABLES)
  foreach(variable ${variables})
    if(variable MATCHES "^(.+)_FOUND_CATKIN_PROJECT$")
      list(APPEND packages ${CMAKE_MATCH_1})
    endif()
  endforeach()
  list(REMOVE_DUPLICATES packages)
  list(REMOVE_DUPLICATES searched)
  foreach(dir ${searched})
    foreach(package ${packages})
      if(IS_DIRECTORY ${dir}/${package})
        file(GLOB_RECURSE headers RELATIVE ${dir} ${dir}/${package}/*.h ${dir}/${package}/*.hpp)
        foreach(header ${headers})
          if(NOT EXISTS ${shadow}/${header})
            file(WRITE ${shadow}/${header}
                 "#error \"<${header}> is a ROS header: the reset_uio core is ROS-free (ROS code goes in src/ros)\"\n")
          endif()
        endforeach()
      endif()
    endforeach()
  endforeach()
  target_include_directories(${target} BEFORE PRIVATE ${shadow})
endfunction()
