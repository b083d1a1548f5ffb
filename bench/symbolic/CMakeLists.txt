# The checked-in generated model (what an embedder compiles) with the product's strict C flags.
add_library(loong_default_model_c STATIC ${PROJECT_SOURCE_DIR}/generated/loong_default/loong_default_model.c)
target_include_directories(loong_default_model_c PUBLIC ${PROJECT_SOURCE_DIR}/generated/loong_default)
target_compile_options(loong_default_model_c PRIVATE -Wall -Wextra -pedantic -Werror)
target_link_libraries(loong_default_model_c PUBLIC m)

add_executable(bench_model bench_model.cpp)
target_link_libraries(bench_model PRIVATE loong_default_model_c loong_generator benchmark::benchmark)
loong_warnings(bench_model)
