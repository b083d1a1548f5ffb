# The generated SQP-RTI solver, loaded through runtime/solver (generated + compiled at test time
# from the airframe files, so every shipped airframe is exercised).
loong_add_test(test_sqp_rti SOURCES test_sqp_rti.cpp LIBS loong_solver loong_airframe)
loong_add_test(test_solver_allocations SOURCES test_solver_allocations.cpp LIBS loong_jit)

# The checked-in default solver compiled for this machine's own ISA (-march=native: AVX-512 where
# the CPU has it): its initial plan must be the declared hover state, and it must fly
# examples/c_solver's straight line. GCC 12.2 with -mavx512f broke init (a constant copied by
# broadcast stores: theta and v_theta became the hover thrust; bench_rti's QPs then failed on
# 183 of 300 cycles): the baseline build cannot see that class of defect.
set(_native_dir ${PROJECT_BINARY_DIR}/test-scratch/solver_native)
add_test(NAME solver_native_isa_closed_loop
  COMMAND sh -c "mkdir -p '${_native_dir}' && \
    cc -std=c99 -O3 -march=native -Wall -Wextra -pedantic -Werror \
       -I'${PROJECT_SOURCE_DIR}/generated/loong_default' \
       '${PROJECT_SOURCE_DIR}/examples/c_solver/main.c' \
       '${PROJECT_SOURCE_DIR}/generated/loong_default/loong_default_model.c' \
       '${PROJECT_SOURCE_DIR}/generated/loong_default/loong_default_ocp.c' \
       '${PROJECT_SOURCE_DIR}/generated/loong_default/loong_default_solver.c' \
       -lm -o '${_native_dir}/c_solver_native' && '${_native_dir}/c_solver_native'")
set_tests_properties(solver_native_isa_closed_loop PROPERTIES
  PASS_REGULAR_EXPRESSION "progress [1-9][0-9][0-9]\\.[0-9]+ m.*not solved: 0")
add_test(NAME solver_native_isa_init_state
  COMMAND sh -c "mkdir -p '${_native_dir}' && \
    cc -std=c99 -O3 -march=native -Wall -Wextra -pedantic -Werror \
       -I'${PROJECT_SOURCE_DIR}/generated/loong_default' \
       '${CMAKE_CURRENT_SOURCE_DIR}/fixtures/init_state_probe.c' \
       '${PROJECT_SOURCE_DIR}/generated/loong_default/loong_default_model.c' \
       '${PROJECT_SOURCE_DIR}/generated/loong_default/loong_default_ocp.c' \
       '${PROJECT_SOURCE_DIR}/generated/loong_default/loong_default_solver.c' \
       -lm -o '${_native_dir}/init_state_probe' && '${_native_dir}/init_state_probe'")
set_tests_properties(solver_native_isa_init_state PROPERTIES
  PASS_REGULAR_EXPRESSION "init mismatches: 0")
