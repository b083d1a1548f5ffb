# One full RTI step of the checked-in default solver (compiled with the project's Release flags,
# linked, no JIT): bench_rti [repeats] [--json OUT].
add_executable(bench_rti bench_rti.cpp)
target_link_libraries(bench_rti PRIVATE loong_solver loong_default_solver_c)
target_compile_definitions(bench_rti PRIVATE LOONG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
loong_warnings(bench_rti)
