# ROS benchmark nodes (bench/ros/*.cpp, one executable each): signal_publisher, latency_probe,
# relay_node, driven by bench/node_bench.sh, bench/soak.sh (RESET_UIO_BUILD_BENCHMARKS); never
# run by the tests.
file(GLOB RUIO_BENCH_ROS_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/bench/ros/*.cpp)
foreach(bench_src ${RUIO_BENCH_ROS_SOURCES})
  get_filename_component(bench_name ${bench_src} NAME_WE)
  add_executable(${bench_name} ${bench_src})
  ruio_use_ros(${bench_name} reset_uio_ros)
endforeach()
