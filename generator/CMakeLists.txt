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
  ocp/quadrotor_mpcc.cpp
  ocp/nlp_functions.cpp
)
target_link_libraries(loong_ocp PUBLIC loong_codegen loong_airframe PRIVATE fmt::fmt)
loong_warnings(loong_ocp)
