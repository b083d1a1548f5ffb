# Benchmark of the structured OCP QP solver (templates/qp) at the real dimensions.
# bench_ocp_qp uses the project's Release flags; bench_ocp_qp_native adds -march=native and
# -ffp-contract=fast (ISO -std=c99 turns FMA contraction off) to show what the generated C gains
# when the embedder compiles for the target CPU.
foreach(_variant IN ITEMS default native)
  if(_variant STREQUAL "default")
    set(_name bench_ocp_qp)
  else()
    set(_name bench_ocp_qp_native)
  endif()
  add_executable(${_name} bench_ocp_qp.cpp bench_qp_instance.c)
  target_include_directories(${_name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                              ${PROJECT_SOURCE_DIR}/templates/qp)
  target_link_libraries(${_name} PRIVATE m)
  if(_variant STREQUAL "native")
    target_compile_options(${_name} PRIVATE -march=native -ffp-contract=fast)
  endif()
  loong_warnings(${_name})
endforeach()
