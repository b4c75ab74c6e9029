# One gtest binary per file in test/unit (core only, no ROS master needed).
# ruio_unit_tests builds them all: one goal, so make -jN runs its compiles in parallel (CMake's
# top-level Makefile is .NOTPARALLEL: goals named one by one on the command line are built one
# after the other, and each test is a single file, so scripts/sanitize_tests.sh used 1 core).
add_custom_target(ruio_unit_tests)
set(RUIO_UNIT_TESTS "")
if(RESET_UIO_UNIT_TESTS)
  file(GLOB RUIO_UNIT_TESTS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/test/unit/*.cpp)
endif()
foreach(test_src ${RUIO_UNIT_TESTS})
  get_filename_component(test_name ${test_src} NAME_WE)
  catkin_add_gtest(${test_name} ${test_src}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  target_link_libraries(${test_name} reset_uio_core ${GTEST_MAIN_LIBRARIES})
  target_compile_definitions(${test_name} PRIVATE
    RUIO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    RUIO_DESIGN_EXE="$<TARGET_FILE:ruio_design>")
  add_dependencies(${test_name} ruio_design)
  ruio_share_precompiled(${test_name} RUIO_UNIT_TEST_PCH ${RUIO_PCH_UNIT_TEST})
  add_dependencies(ruio_unit_tests ${test_name})
endforeach()

# One gtest binary per file in test/unit_ros: the ROS wrapper's ROS-free parts (param
# parsing), linked with reset_uio_ros; still no master needed.
file(GLOB RUIO_UNIT_ROS_TESTS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/test/unit_ros/*.cpp)
foreach(test_src ${RUIO_UNIT_ROS_TESTS})
  get_filename_component(test_name ${test_src} NAME_WE)
  catkin_add_gtest(${test_name} ${test_src} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  ruio_use_ros(${test_name} reset_uio_ros ${GTEST_MAIN_LIBRARIES})
  target_compile_definitions(${test_name} PRIVATE RUIO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()

# rostest: each test/integration/NAME.test with a NAME.cpp is a gtest node; a .test
# without one (python test nodes) is added as is.
find_package(rostest REQUIRED)
file(GLOB RUIO_ROSTESTS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/test/integration/*.test)
foreach(launch_file ${RUIO_ROSTESTS})
  get_filename_component(test_name ${launch_file} NAME_WE)
  set(test_src ${PROJECT_SOURCE_DIR}/test/integration/${test_name}.cpp)
  if(EXISTS ${test_src})
    add_rostest_gtest(${test_name} ${launch_file} ${test_src})
    ruio_use_ros(${test_name} reset_uio_ros)
    ruio_share_precompiled(${test_name} RUIO_ROSTEST_PCH ${RUIO_PCH_ROSTEST})
  else()
    add_rostest(${launch_file})
  endif()
endforeach()
