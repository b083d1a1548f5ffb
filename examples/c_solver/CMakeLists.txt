# A C-only embedding of the whole solver: loong_add_solver() regenerates the SQP-RTI MPCC of
# airframes/default.yaml at build time; the program (no C++ in this target) flies 6 s of a
# straight line on the discrete model. The test checks the progress: starting from hover, the
# MPCC must accelerate to the progress-speed cap (50 m/s), which covers more than 100 m in 6 s.
loong_add_solver(example_default_solver AIRFRAME ${PROJECT_SOURCE_DIR}/airframes/default.yaml)
add_executable(example_c_solver main.c)
target_link_libraries(example_c_solver PRIVATE example_default_solver)
target_compile_options(example_c_solver PRIVATE -Wall -Wextra -pedantic -Werror)
set_target_properties(example_c_solver PROPERTIES LINKER_LANGUAGE C C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
loong_add_output_test(NAME example_c_solver COMMAND $<TARGET_FILE:example_c_solver>
  MATCH "progress [1-9][0-9][0-9]\\.[0-9]+ m.*not solved: 0")
