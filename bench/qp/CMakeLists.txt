# Benchmark of the structured OCP QP solver (templates/qp) at the real dimensions.
# bench_ocp_qp uses the project's Release flags; bench_ocp_qp_native adds -march=native and
# -ffp-contract=fast (ISO -std=c99 turns FMA contraction off) to show what the generated C gains
# when the embedder compiles for the target CPU. bench_ocp_qp_sparse uses the quadrotor A/B
# sparsity pattern (LQP_A_PATTERN / LQP_B_PATTERN, cfg_bench_sparse.h); bench_ocp_qp_sparse_native
# combines both.
foreach(_variant IN ITEMS default native sparse sparse_native)
  if(_variant STREQUAL "default")
    set(_name bench_ocp_qp)
    set(_inst bench_qp_instance.c)
  elseif(_variant STREQUAL "native")
    set(_name bench_ocp_qp_native)
    set(_inst bench_qp_instance.c)
  else()
    set(_name bench_ocp_qp_${_variant})
    set(_inst bench_qp_sparse_instance.c)
  endif()
  add_executable(${_name} bench_ocp_qp.cpp ${_inst})
  if(_variant MATCHES "^sparse")
    target_compile_definitions(${_name} PRIVATE BENCH_QP_SPARSE)
  endif()
  target_include_directories(${_name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                              ${PROJECT_SOURCE_DIR}/templates/qp)
  target_link_libraries(${_name} PRIVATE m)
  if(_variant MATCHES "native$")
    target_compile_options(${_name} PRIVATE -march=native -ffp-contract=fast)
  endif()
  loong_warnings(${_name})
endforeach()

# Phase split of one iteration (residuals, factorisation, solves, step length), Release flags.
add_executable(bench_ocp_qp_split bench_ocp_qp_split.cpp)
target_include_directories(bench_ocp_qp_split PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                                      ${PROJECT_SOURCE_DIR}/templates/qp)
target_link_libraries(bench_ocp_qp_split PRIVATE m)
loong_warnings(bench_ocp_qp_split)
