# loong_add_solver(<target> AIRFRAME <file.yaml> [OUT_DIR <dir>])
#
# Regenerates an airframe's SQP-RTI solver at build time with `loong generate` and builds it as a
# static C library <target> (C99, strict warnings) whose include directory holds the generated
# headers (<name>_solver.h is the embedder's header; <name>_model.h the continuous model).
# Works in-tree and, after `cmake --install`, through find_package(loong).
# The generated files are named after the airframe's `name` key, read from the file here.
function(loong_add_solver target)
  cmake_parse_arguments(A "" "AIRFRAME;OUT_DIR" "" ${ARGN})
  if(NOT A_AIRFRAME)
    message(FATAL_ERROR "loong_add_solver(${target}): AIRFRAME <file.yaml> is required")
  endif()
  get_filename_component(_airframe "${A_AIRFRAME}" ABSOLUTE)
  if(NOT EXISTS "${_airframe}")
    message(FATAL_ERROR "loong_add_solver(${target}): airframe file ${_airframe} does not exist")
  endif()
  file(STRINGS "${_airframe}" _name_line REGEX "^name:[ \t]*[A-Za-z_][A-Za-z0-9_]*")
  if(NOT _name_line)
    message(FATAL_ERROR "loong_add_solver(${target}): ${_airframe} has no top-level 'name: <C identifier>' line")
  endif()
  string(REGEX REPLACE "^name:[ \t]*([A-Za-z_][A-Za-z0-9_]*).*" "\\1" _name "${_name_line}")
  if(NOT A_OUT_DIR)
    set(A_OUT_DIR "${CMAKE_CURRENT_BINARY_DIR}/${target}_generated")
  endif()
  if(TARGET loong)
    set(_exe $<TARGET_FILE:loong>)
    set(_dep loong)
  elseif(TARGET loong::loong)
    set(_exe $<TARGET_FILE:loong::loong>)
    set(_dep loong::loong)
  else()
    message(FATAL_ERROR "loong_add_solver(${target}): no loong executable (build in-tree or find_package(loong))")
  endif()
  set(_sources "${A_OUT_DIR}/${_name}_model.c" "${A_OUT_DIR}/${_name}_ocp.c"
               "${A_OUT_DIR}/${_name}_solver.c")
  set(_outputs ${_sources} "${A_OUT_DIR}/${_name}_model.h" "${A_OUT_DIR}/${_name}_ocp.h"
               "${A_OUT_DIR}/${_name}_solver.h" "${A_OUT_DIR}/${_name}_config.h"
               "${A_OUT_DIR}/ocp_qp.c" "${A_OUT_DIR}/ocp_qp_checks.c" "${A_OUT_DIR}/ocp_qp_kernels.c"
               "${A_OUT_DIR}/ocp_qp_riccati.c" "${A_OUT_DIR}/ocp_qp_ipm.c" "${A_OUT_DIR}/sqp_rti.c")
  add_custom_command(
    OUTPUT ${_outputs}
    COMMAND ${_exe} generate --airframe "${_airframe}" --out "${A_OUT_DIR}"
    DEPENDS ${_dep} "${_airframe}"
    COMMENT "loong: generating ${_name} from ${A_AIRFRAME}"
    VERBATIM)
  add_library(${target} STATIC ${_sources})
  # The templates included by <name>_solver.c are outputs of the same command: rebuild on change.
  set_source_files_properties("${A_OUT_DIR}/${_name}_solver.c" PROPERTIES
                              OBJECT_DEPENDS "${A_OUT_DIR}/ocp_qp.c;${A_OUT_DIR}/ocp_qp_checks.c;${A_OUT_DIR}/ocp_qp_kernels.c;${A_OUT_DIR}/ocp_qp_riccati.c;${A_OUT_DIR}/ocp_qp_ipm.c;${A_OUT_DIR}/sqp_rti.c")
  set_target_properties(${target} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF LINKER_LANGUAGE C)
  target_include_directories(${target} PUBLIC "${A_OUT_DIR}")
  target_compile_options(${target} PRIVATE -Wall -Wextra -pedantic -Werror)
  target_link_libraries(${target} PUBLIC m)
endfunction()
