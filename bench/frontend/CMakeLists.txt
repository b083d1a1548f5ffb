# Front end along the SUPER mission: median / p99 CPU time per module and per cycle.
add_executable(bench_frontend bench_frontend.cpp)
target_link_libraries(bench_frontend PRIVATE loong_frontend loong_sim nlohmann_json::nlohmann_json fmt::fmt)
loong_warnings(bench_frontend)
