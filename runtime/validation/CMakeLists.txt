# `loong validate`: generated code against CVODE, Ipopt and a SuiteSparse KKT oracle. Headers are
# included as "validation/<name>.hpp".
add_library(loong_validation
  check_report.cpp
  compiled_code.cpp
  constraint_check.cpp
  reference_code.cpp
  flight_states.cpp
  integrator_check.cpp
  mpcc_case.cpp
  mpcc_nlp.cpp
  nlp_stage_composition.cpp
  generated_folder.cpp
  solver_check.cpp
  qp_kkt_check.cpp
  validate.cpp
)
target_include_directories(loong_validation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(loong_validation
  PUBLIC loong_reference loong_jit loong_ocp loong_generator loong_solver loong_solver_codegen loong_plot loong_models Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt)
loong_warnings(loong_validation)
