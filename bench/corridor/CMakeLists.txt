# Corridor generation on the SUPER benchmark map: median / p99 per corridor.
add_executable(bench_corridor bench_corridor.cpp)
target_link_libraries(bench_corridor PRIVATE loong_corridor loong_sim)
target_compile_definitions(bench_corridor PRIVATE LOONG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
loong_warnings(bench_corridor)
