# Reference tools that validate generated code: CVODE integrator, Ipopt NLP wrapper and a
# UMFPACK sparse-solve oracle. Headers are included as "reference/<name>.hpp".
add_library(loong_reference
  c_model_adapter.cpp
  cvode_integrator.cpp
  cvode_status.cpp
  ipopt_nlp.cpp
  ipopt_status.cpp
  ipopt_tnlp_adapter.cpp
  sparse_csc.cpp
  umfpack_solver.cpp
)
target_include_directories(loong_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(loong_reference
  PUBLIC Eigen3::Eigen
  PRIVATE loong_sundials PkgConfig::IPOPT SuiteSparse::umfpack)
loong_warnings(loong_reference)
