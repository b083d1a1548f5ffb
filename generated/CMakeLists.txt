# The checked-in generated code (what an embedder compiles), built with the product's strict C
# flags. loong_default_model_c: the model alone (benchmarks, the flight plant);
# <name>_solver_c: the whole SQP-RTI solver of each checked-in airframe.
add_library(loong_default_model_c STATIC ${CMAKE_CURRENT_SOURCE_DIR}/loong_default/loong_default_model.c)
target_include_directories(loong_default_model_c PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/loong_default)
target_compile_options(loong_default_model_c PRIVATE -Wall -Wextra -pedantic -Werror)
target_link_libraries(loong_default_model_c PUBLIC m)

# Target flags for the checked-in solvers, as an embedder compiles for its flight computer (e.g.
# -march=native to benchmark for this machine's ISA). Empty: the baseline ISA, with the QP's
# run-time AVX2 dispatch. tests/solver checks a -march=native build of the default solver.
set(LOONG_SOLVER_ARCH_FLAGS "" CACHE STRING "extra C flags for the checked-in solvers")
separate_arguments(_arch_flags UNIX_COMMAND "${LOONG_SOLVER_ARCH_FLAGS}")

foreach(_name IN ITEMS loong_default racer_5inch)
  set(_dir ${CMAKE_CURRENT_SOURCE_DIR}/${_name})
  add_library(${_name}_solver_c STATIC ${_dir}/${_name}_model.c ${_dir}/${_name}_ocp.c
                                       ${_dir}/${_name}_solver.c)
  # The model functions are also in loong_default_model_c: keep this library's copy separate
  # by linking one or the other, never both.
  target_include_directories(${_name}_solver_c PUBLIC ${_dir})
  set_target_properties(${_name}_solver_c PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
                                                     C_EXTENSIONS OFF)
  target_compile_options(${_name}_solver_c PRIVATE -Wall -Wextra -pedantic -Werror ${_arch_flags})
  target_link_libraries(${_name}_solver_c PUBLIC m)
endforeach()
