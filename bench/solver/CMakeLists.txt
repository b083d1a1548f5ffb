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
