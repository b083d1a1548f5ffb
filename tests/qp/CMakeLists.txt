# Tests of the structured OCP QP solver (templates/qp). Each inst_*.c compiles ocp_qp.c with its
# own cfg_*.h (own name prefix), so several instances link into one test executable.
add_library(loong_qp_test_instances STATIC
  inst_real.c inst_small.c inst_fewer.c inst_mid.c inst_tiny.c inst_nog.c inst_sparse.c)
target_include_directories(loong_qp_test_instances
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  PRIVATE ${PROJECT_SOURCE_DIR}/templates/qp)
target_link_libraries(loong_qp_test_instances PRIVATE m)
loong_warnings(loong_qp_test_instances)

add_library(loong_qp_test_support STATIC qp_problem.cpp qp_kkt_oracle.cpp)
target_include_directories(loong_qp_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(loong_qp_test_support PUBLIC loong_qp_test_instances SuiteSparse::umfpack)
loong_warnings(loong_qp_test_support)

loong_add_test(test_ocp_qp
  SOURCES test_ocp_qp_oracle.cpp test_ocp_qp_properties.cpp test_ocp_qp_compile.cpp
  LIBS loong_qp_test_support
  LABELS qp)
