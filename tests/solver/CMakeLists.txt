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

# Failure paths (forced QP failures, huge finite inputs, invalid options) and the randomized
# campaign (issue 16, item 5). The campaign is a program (solver_campaign --rti-steps N --qps M:
# 10^4 each is the full run); ctest runs a short bounded one, judged by its exit code (non-zero
# on any NaN output, any failed step that changed the plan, or a perturbation kind not run).
loong_add_test(test_sqp_failure_paths SOURCES test_sqp_failure_paths.cpp
               LIBS loong_solver loong_default_solver_c)
add_executable(solver_campaign solver_campaign.cpp)
target_link_libraries(solver_campaign PRIVATE loong_solver loong_default_solver_c)
loong_warnings(solver_campaign)
add_test(NAME solver_campaign.bounded
         COMMAND solver_campaign --rti-steps 600 --qps 600 --seed 3 --min-each 5)

# Issue 16 item 9: the failure-path tests, the QP record replay and the campaign also run once on
# a Release build of the checked-in generated code (-O3 -DNDEBUG, no sanitizer instrumentation:
# what an embedder ships), so an optimiser-only defect cannot hide behind the Debug/ASan build.
set(_gd ${PROJECT_SOURCE_DIR}/generated/loong_default)
add_library(loong_default_solver_c_release STATIC ${_gd}/loong_default_model.c
            ${_gd}/loong_default_ocp.c ${_gd}/loong_default_solver.c)
target_include_directories(loong_default_solver_c_release PUBLIC ${_gd})
set_target_properties(loong_default_solver_c_release PROPERTIES C_STANDARD 99
                      C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
# Replaces the directory's options (a sanitizer build's -fsanitize ... -O1).
set_property(TARGET loong_default_solver_c_release PROPERTY COMPILE_OPTIONS
             -O3 -DNDEBUG -Wall -Wextra -pedantic -Werror)
target_link_libraries(loong_default_solver_c_release PUBLIC m)
loong_add_test(test_sqp_failure_paths_release SUFFIX .release SOURCES test_sqp_failure_paths.cpp
               LIBS loong_solver loong_default_solver_c_release)
loong_add_test(test_qp_record_replay_release SUFFIX .release SOURCES test_qp_record_replay.cpp
               LIBS loong_solver loong_default_solver_c_release)
add_executable(solver_campaign_release solver_campaign.cpp)
target_link_libraries(solver_campaign_release PRIVATE loong_solver loong_default_solver_c_release)
loong_warnings(solver_campaign_release)
add_test(NAME solver_campaign.bounded_release
         COMMAND solver_campaign_release --rti-steps 600 --qps 600 --seed 4 --min-each 5)
target_compile_definitions(test_qp_record_replay_release PRIVATE LOONG_TEST_VARIANT="_release")
loong_add_test(test_general_constraints SOURCES test_general_constraints.cpp
               LIBS loong_solver loong_airframe)
