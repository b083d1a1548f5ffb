# The checked-in generated model (what an embedder compiles) with the product's strict C flags.
# Shared by the benchmarks (bench/symbolic) and the flight plant (runtime/plant).
add_library(loong_default_model_c STATIC ${CMAKE_CURRENT_SOURCE_DIR}/loong_default/loong_default_model.c)
target_include_directories(loong_default_model_c PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/loong_default)
target_compile_options(loong_default_model_c PRIVATE -Wall -Wextra -pedantic -Werror)
target_link_libraries(loong_default_model_c PUBLIC m)
