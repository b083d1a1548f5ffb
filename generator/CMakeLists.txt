# The symbolic engine (expressions, AD, simplification, CSE), the C emitter and the models.
add_library(loong_symbolic
  symbolic/expr.cpp
  symbolic/matrix.cpp
  symbolic/function.cpp
  symbolic/eval.cpp
  symbolic/ad.cpp
  symbolic/substitute.cpp
)
target_include_directories(loong_symbolic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(loong_symbolic PUBLIC fmt::fmt)
loong_warnings(loong_symbolic)

add_library(loong_codegen codegen/c_emitter.cpp)
target_link_libraries(loong_codegen PUBLIC loong_symbolic nlohmann_json::nlohmann_json)
loong_warnings(loong_codegen)

add_library(loong_models models/quadrotor.cpp)
target_link_libraries(loong_models PUBLIC loong_symbolic Eigen3::Eigen)
loong_warnings(loong_models)

# What the `loong generate` command drives: airframe -> model (and solver) C code.
add_library(loong_generator model_codegen.cpp)
target_include_directories(loong_generator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(loong_generator PUBLIC loong_codegen loong_models)
loong_warnings(loong_generator)

# Airframe files (YAML) -> model parameters, limits, MPCC settings.
add_library(loong_airframe airframe/airframe.cpp)
target_link_libraries(loong_airframe PUBLIC loong_models yaml-cpp PRIVATE fmt::fmt)
loong_warnings(loong_airframe)
target_link_libraries(loong_generator PUBLIC loong_airframe)

# The generic OCP layer (discretisation, stage cost/dynamics functions) and the quadrotor MPCC.
add_library(loong_ocp
  ocp/integrator.cpp
  ocp/ocp_problem.cpp
  ocp/stage_functions.cpp
  ocp/substep_composition.cpp
  ocp/quadrotor_mpcc.cpp
  ocp/nlp_functions.cpp
  ocp/constraint_functions.cpp
)
target_link_libraries(loong_ocp PUBLIC loong_codegen loong_airframe PRIVATE fmt::fmt)
loong_warnings(loong_ocp)

# The solver templates embedded as strings (cmake/EmbedTemplates.cmake), and the generator of a
# whole solver folder: model + OCP stage functions + config header + templates.
set(_loong_templates
  ${PROJECT_SOURCE_DIR}/templates/qp/ocp_qp.h
  ${PROJECT_SOURCE_DIR}/templates/qp/ocp_qp.c
  ${PROJECT_SOURCE_DIR}/templates/qp/ocp_qp_checks.c
  ${PROJECT_SOURCE_DIR}/templates/qp/ocp_qp_kernels.c
  ${PROJECT_SOURCE_DIR}/templates/qp/ocp_qp_riccati.c
  ${PROJECT_SOURCE_DIR}/templates/qp/ocp_qp_ipm.c
  ${PROJECT_SOURCE_DIR}/templates/sqp/sqp_rti.h
  ${PROJECT_SOURCE_DIR}/templates/sqp/sqp_rti.c
  ${PROJECT_SOURCE_DIR}/templates/sqp/loong_solver_interface.h)
set(_loong_template_names ocp_qp.h ocp_qp.c ocp_qp_checks.c ocp_qp_kernels.c ocp_qp_riccati.c
  ocp_qp_ipm.c sqp_rti.h sqp_rti.c loong_solver_interface.h)
set(_loong_template_cpp ${CMAKE_CURRENT_BINARY_DIR}/template_files.cpp)
add_custom_command(
  OUTPUT ${_loong_template_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUT=${_loong_template_cpp} "-DFILES=${_loong_templates}"
          "-DNAMES=${_loong_template_names}" -P ${PROJECT_SOURCE_DIR}/cmake/EmbedTemplates.cmake
  DEPENDS ${_loong_templates} ${PROJECT_SOURCE_DIR}/cmake/EmbedTemplates.cmake
  COMMENT "Embedding solver templates"
  VERBATIM)
add_library(loong_solver_codegen solver/solver_codegen.cpp ${_loong_template_cpp})
target_include_directories(loong_solver_codegen PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/solver)
target_link_libraries(loong_solver_codegen PUBLIC loong_generator loong_ocp PRIVATE fmt::fmt)
loong_warnings(loong_solver_codegen)
