# One gtest binary per file in test/unit/<room>/ (core only, no ROS master needed), named after
# the file: the names must be unique across the rooms. The tests reach the core's internal
# headers ("core/<room>/x.h", src/) and the shared fixtures of test/unit ("paper_fixture.h").
# scripts/test_manifest.py lists the result file each test below must leave (test/manifest.txt):
# a test added here without regenerating the manifest fails `./scripts/ruio test`.
# ruio_unit_tests builds them all: one goal, so make -jN runs its compiles in parallel (CMake's
# top-level Makefile is .NOTPARALLEL: goals named one by one on the command line are built one
# after the other, and each test is a single file, so scripts/sanitize_tests.sh used 1 core).
add_custom_target(ruio_unit_tests)
set(RUIO_UNIT_TESTS "")
if(RESET_UIO_UNIT_TESTS)
  file(GLOB_RECURSE RUIO_UNIT_TESTS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/test/unit/*.cpp)
endif()
set(RUIO_UNIT_TEST_NAMES "")
foreach(test_src ${RUIO_UNIT_TESTS})
  get_filename_component(test_name ${test_src} NAME_WE)
  if(test_name IN_LIST RUIO_UNIT_TEST_NAMES)
    message(FATAL_ERROR "two unit tests named ${test_name} (test/unit/*/${test_name}.cpp): rename one")
  endif()
  list(APPEND RUIO_UNIT_TEST_NAMES ${test_name})
  catkin_add_gtest(${test_name} ${test_src}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  target_link_libraries(${test_name} reset_uio_core ${GTEST_MAIN_LIBRARIES})
  target_include_directories(${test_name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/test/unit)
  target_compile_definitions(${test_name} PRIVATE
    RUIO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    RUIO_DESIGN_EXE="$<TARGET_FILE:ruio_design>")
  add_dependencies(${test_name} ruio_design)
  ruio_share_precompiled(${test_name} RUIO_UNIT_TEST_PCH ${RUIO_PCH_UNIT_TEST})
  add_dependencies(ruio_unit_tests ${test_name})
  list(APPEND RUIO_RUN_TOGETHER _run_tests_${PROJECT_NAME}_gtest_${test_name})
endforeach()

# One gtest binary per file in test/unit_ros (and sub-folders): the ROS wrapper's ROS-free
# parts (param parsing), linked with reset_uio_ros; still no master needed.
file(GLOB_RECURSE RUIO_UNIT_ROS_TESTS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/test/unit_ros/*.cpp)
foreach(test_src ${RUIO_UNIT_ROS_TESTS})
  get_filename_component(test_name ${test_src} NAME_WE)
  catkin_add_gtest(${test_name} ${test_src} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  ruio_use_ros(${test_name} reset_uio_ros ${GTEST_MAIN_LIBRARIES})
  list(APPEND RUIO_RUN_TOGETHER _run_tests_${PROJECT_NAME}_gtest_${test_name})
  target_compile_definitions(${test_name} PRIVATE RUIO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()

# rostest: each test/integration/NAME.test with a NAME.cpp is a gtest node; a .test
# without one (python test nodes) is added as is.
find_package(rostest REQUIRED)
# Rostests with wall-clock thresholds (a 1 kHz stream, sync_timeout, a /clock driven by the
# test): run alone, never beside another rostest (ruio_run_tests_alone below).
set(RUIO_ALONE_ROSTESTS soak_short late_input diagnostics_jump)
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
  if(test_name IN_LIST RUIO_ALONE_ROSTESTS)
    list(APPEND RUIO_RUN_ALONE run_tests_${PROJECT_NAME}_rostest_test_integration_${test_name}.test)
  else()
    list(APPEND RUIO_RUN_TOGETHER _run_tests_${PROJECT_NAME}_rostest_test_integration_${test_name}.test)
  endif()
endforeach()

# catkin's run_tests as two goals (scripts/ruio run_ros_tests): ruio_run_tests_together (clean
# the results, build every test, run them make -j at a time), then ruio_run_tests_alone, run
# with -j1: the rostests that hold wall-clock thresholds, each beside no other test.
add_custom_target(ruio_run_tests_together)
add_custom_target(ruio_run_tests_alone)
if(RUIO_RUN_TOGETHER)
  add_dependencies(ruio_run_tests_together ${RUIO_RUN_TOGETHER})
endif()
if(RUIO_RUN_ALONE)
  add_dependencies(ruio_run_tests_alone ${RUIO_RUN_ALONE})
endif()
