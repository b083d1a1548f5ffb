# LiDAR / world timing; prints medians (run the Release build).
add_executable(bench_sim_lidar bench_lidar.cpp)
target_link_libraries(bench_sim_lidar PRIVATE loong_sim)
loong_warnings(bench_sim_lidar)
target_compile_definitions(bench_sim_lidar PRIVATE LOONG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
