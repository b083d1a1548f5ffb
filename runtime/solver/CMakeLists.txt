# C++ handle on a generated MPCC solver of any airframe (linked, or generated + compiled +
# loaded at run time through runtime/jit). Header: "solver/mpcc_solver.hpp".
# Recorded QPs (qp_record.hpp): the file format alone, for the replay bench and the tests.
add_library(loong_qp_record qp_record.cpp)
target_include_directories(loong_qp_record PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..
                                                  ${PROJECT_SOURCE_DIR}/templates/sqp)
loong_warnings(loong_qp_record)
add_library(loong_solver mpcc_solver.cpp circle_scenario.cpp airframe_bounds.cpp rti_benchmark.cpp)
target_include_directories(loong_solver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..
                                               ${PROJECT_SOURCE_DIR}/templates/sqp)
target_link_libraries(loong_solver PUBLIC loong_jit Eigen3::Eigen nlohmann_json::nlohmann_json PUBLIC loong_airframe loong_qp_record PRIVATE loong_solver_codegen)
loong_warnings(loong_solver)
