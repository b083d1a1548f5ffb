# The generated SQP-RTI solver, loaded through runtime/solver (generated + compiled at test time
# from the airframe files, so every shipped airframe is exercised).
loong_add_test(test_sqp_rti SOURCES test_sqp_rti.cpp LIBS loong_solver loong_airframe)
loong_add_test(test_mpcc_solver_arch SOURCES test_mpcc_solver_arch.cpp
               LIBS loong_solver loong_default_solver_c)
loong_add_test(test_qp_record_replay SOURCES test_qp_record_replay.cpp
               LIBS loong_solver loong_default_solver_c)
loong_add_test(test_solver_allocations SOURCES test_solver_allocations.cpp LIBS loong_jit)

# The checked-in default solver compiled for this machine's own ISA (-march=native: AVX-512 where
# the CPU has it): its initial plan must be the declared hover state, and it must fly
# examples/c_solver's straight line. GCC 12.2 with -mavx512f broke init (a constant copied by
# broadcast stores: theta and v_theta became the hover thrust; bench_rti's QPs then failed on
# 183 of 300 cycles): the baseline build cannot see that class of defect.
set(_native_dir ${PROJECT_BINARY_DIR}/test-scratch/solver_native)
set(_gen ${PROJECT_SOURCE_DIR}/generated/loong_default)
# One program (main_c plus the three generated units) built with -march=native and run.
function(loong_native_solver_test name main_c pass_regex)
  loong_add_output_test(NAME ${name} MATCH "${pass_regex}"
    COMMAND sh -c "mkdir -p '${_native_dir}' && \
      cc -std=c99 -O3 -march=native -Wall -Wextra -pedantic -Werror -I'${_gen}' '${main_c}' \
         '${_gen}/loong_default_model.c' '${_gen}/loong_default_ocp.c' \
         '${_gen}/loong_default_solver.c' -lm -o '${_native_dir}/${name}' && '${_native_dir}/${name}'")
endfunction()
loong_native_solver_test(solver_native_isa_closed_loop ${PROJECT_SOURCE_DIR}/examples/c_solver/main.c
                         "progress [1-9][0-9][0-9]\\.[0-9]+ m.*not solved: 0")
loong_native_solver_test(solver_native_isa_init_state
                         ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/init_state_probe.c "init mismatches: 0")
loong_add_test(test_general_constraints SOURCES test_general_constraints.cpp
               LIBS loong_solver loong_airframe)
