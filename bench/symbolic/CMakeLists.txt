# loong_default_model_c is defined in generated/CMakeLists.txt.
add_executable(bench_model bench_model.cpp)
target_link_libraries(bench_model PRIVATE loong_default_model_c loong_generator benchmark::benchmark)
loong_warnings(bench_model)
