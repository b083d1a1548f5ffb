# One full RTI step of the checked-in default solver (linked, no JIT): bench_rti [repeats]
# [--json OUT]. bench_rti runs the solver as the project builds it (baseline x86-64 ISA plus
# LOONG_SOLVER_ARCH_FLAGS; the QP picks its AVX2+FMA kernel at run time); bench_rti_native
# compiles the same generated C with -march=native, i.e. a solver built on and for this machine
# (how the issue's HPIPM reference numbers were taken). Both print "solver_isa" in their JSON.
set(_gen ${PROJECT_SOURCE_DIR}/generated/loong_default)
add_library(loong_default_solver_native_c STATIC ${_gen}/loong_default_model.c
                                                 ${_gen}/loong_default_ocp.c
                                                 ${_gen}/loong_default_solver.c)
target_include_directories(loong_default_solver_native_c PUBLIC ${_gen})
set_target_properties(loong_default_solver_native_c PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
                                                               C_EXTENSIONS OFF)
target_compile_options(loong_default_solver_native_c PRIVATE -Wall -Wextra -pedantic -Werror
                                                             -march=native)
target_link_libraries(loong_default_solver_native_c PUBLIC m)

foreach(_variant IN ITEMS baseline native)
  if(_variant STREQUAL "baseline")
    set(_name bench_rti)
    set(_lib loong_default_solver_c)
    set(_isa "baseline (+ LOONG_SOLVER_ARCH_FLAGS '${LOONG_SOLVER_ARCH_FLAGS}')")
  else()
    set(_name bench_rti_native)
    set(_lib loong_default_solver_native_c)
    set(_isa "native (-march=native)")
  endif()
  add_executable(${_name} bench_rti.cpp)
  target_link_libraries(${_name} PRIVATE loong_solver ${_lib})
  target_compile_definitions(${_name} PRIVATE LOONG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                              LOONG_BENCH_SOLVER_ISA="${_isa}")
  loong_warnings(${_name})
endforeach()

# Replay of recorded QPs (runtime/solver/qp_record.hpp) cold and as the loop solved them, with the
# QP template at the default airframe's dimensions: bench_qp_replay DIR [--repeats R] [--json OUT].
add_library(loong_replay_qp_c STATIC replay_qp_default.c)
target_include_directories(loong_replay_qp_c PUBLIC ${PROJECT_SOURCE_DIR}/templates/qp ${_gen})
set_target_properties(loong_replay_qp_c PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
                                                   C_EXTENSIONS OFF)
target_compile_options(loong_replay_qp_c PRIVATE -Wall -Wextra -pedantic -Werror)
target_link_libraries(loong_replay_qp_c PUBLIC m)
add_executable(bench_qp_replay bench_qp_replay.cpp)
target_link_libraries(bench_qp_replay PRIVATE loong_qp_record loong_replay_qp_c fmt::fmt
                                              nlohmann_json::nlohmann_json)
# LOONG_REPLAY_BASELINE_QP_DIR=<another tree>/templates/qp: bench_qp_replay_baseline solves the same
# records with that tree's QP template (e.g. main's, exported with git archive), for side-by-side
# numbers in one session.
set(LOONG_REPLAY_BASELINE_QP_DIR "" CACHE PATH "templates/qp of a baseline tree for bench_qp_replay_baseline")
if(LOONG_REPLAY_BASELINE_QP_DIR)
  add_library(loong_replay_qp_baseline_c STATIC replay_qp_default.c)
  target_include_directories(loong_replay_qp_baseline_c PUBLIC ${LOONG_REPLAY_BASELINE_QP_DIR} ${_gen})
  set_target_properties(loong_replay_qp_baseline_c PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
                                                              C_EXTENSIONS OFF)
  target_compile_options(loong_replay_qp_baseline_c PRIVATE -Wall -Wextra -pedantic -Werror)
  target_link_libraries(loong_replay_qp_baseline_c PUBLIC m)
  add_executable(bench_qp_replay_baseline bench_qp_replay.cpp)
  target_link_libraries(bench_qp_replay_baseline PRIVATE loong_qp_record loong_replay_qp_baseline_c
                                                         fmt::fmt nlohmann_json::nlohmann_json)
  target_compile_definitions(bench_qp_replay_baseline PRIVATE LOONG_REPLAY_NO_FIXED_BOUND)
  loong_warnings(bench_qp_replay_baseline)
endif()
loong_warnings(bench_qp_replay)
