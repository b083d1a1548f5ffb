# A C-only embedding: the model of airframes/default.yaml is regenerated at build time by
# loong_add_solver() and linked into a plain C program (no C++ in this target).
loong_add_solver(example_default_model AIRFRAME ${PROJECT_SOURCE_DIR}/airframes/default.yaml)
add_executable(example_c_model main.c)
target_link_libraries(example_c_model PRIVATE example_default_model)
target_compile_options(example_c_model PRIVATE -Wall -Wextra -pedantic -Werror)
set_target_properties(example_c_model PROPERTIES LINKER_LANGUAGE C)

# The example's yaw rate after 0.5 s equals the analytic tau_z t / J_zz = 0.02 * 0.1 N * 0.5 s / 0.062.
loong_add_output_test(NAME example_c_model COMMAND $<TARGET_FILE:example_c_model>
  MATCH "yaw rate = 0\\.0161 rad/s")
