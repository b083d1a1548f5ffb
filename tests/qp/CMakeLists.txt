# Tests of the structured OCP QP solver (templates/qp). Each fixtures/inst_*.c compiles ocp_qp.c
# with its own cfg_*.h (own name prefix), so several instances link into one test executable.
set(_fx ${CMAKE_CURRENT_SOURCE_DIR}/fixtures)
add_library(loong_qp_test_instances STATIC
  ${_fx}/inst_real.c ${_fx}/inst_small.c ${_fx}/inst_fewer.c ${_fx}/inst_mid.c ${_fx}/inst_tiny.c
  ${_fx}/inst_nog.c ${_fx}/inst_sparse.c ${_fx}/inst_sparse_portable.c ${_fx}/inst_default.c
  ${_fx}/inst_gen.c)
# templates/qp before generated/loong_default (which holds copies of ocp_qp.c/h): the tests
# compile the template; the default airframe's config header comes from generated/.
target_include_directories(loong_qp_test_instances
  PUBLIC ${_fx}
  PRIVATE ${PROJECT_SOURCE_DIR}/templates/qp ${PROJECT_SOURCE_DIR}/generated/loong_default)
target_link_libraries(loong_qp_test_instances PRIVATE m)
loong_warnings(loong_qp_test_instances)

add_library(loong_qp_test_support STATIC ${_fx}/qp_problem.cpp ${_fx}/qp_kkt_oracle.cpp)
target_include_directories(loong_qp_test_support PUBLIC ${_fx})
target_link_libraries(loong_qp_test_support PUBLIC loong_qp_test_instances SuiteSparse::umfpack)
loong_warnings(loong_qp_test_support)

loong_add_test(test_ocp_qp
  SOURCES test_ocp_qp_oracle.cpp test_ocp_qp_properties.cpp test_ocp_qp_compile.cpp
          test_ocp_qp_recorded.cpp test_ocp_qp_general_rows.cpp
  LIBS loong_qp_test_support loong_qp_record
  LABELS qp)
target_compile_definitions(test_ocp_qp PRIVATE
  LOONG_QP_RECORDED_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fixtures/recorded")

# Issue 16 item 9: the same QP tests on a Release build of the QP template (-O3 -DNDEBUG, no
# sanitizer instrumentation in the C instances).
add_library(loong_qp_test_instances_release STATIC
  ${_fx}/inst_real.c ${_fx}/inst_small.c ${_fx}/inst_fewer.c ${_fx}/inst_mid.c ${_fx}/inst_tiny.c
  ${_fx}/inst_nog.c ${_fx}/inst_sparse.c ${_fx}/inst_sparse_portable.c ${_fx}/inst_default.c)
target_include_directories(loong_qp_test_instances_release
  PUBLIC ${_fx}
  PRIVATE ${PROJECT_SOURCE_DIR}/templates/qp ${PROJECT_SOURCE_DIR}/generated/loong_default)
target_link_libraries(loong_qp_test_instances_release PRIVATE m)
set_property(TARGET loong_qp_test_instances_release PROPERTY COMPILE_OPTIONS
             -O3 -DNDEBUG -Wall -Wextra -Wpedantic -Werror)
add_library(loong_qp_test_support_release STATIC ${_fx}/qp_problem.cpp ${_fx}/qp_kkt_oracle.cpp)
target_include_directories(loong_qp_test_support_release PUBLIC ${_fx})
target_link_libraries(loong_qp_test_support_release
  PUBLIC loong_qp_test_instances_release SuiteSparse::umfpack)
loong_warnings(loong_qp_test_support_release)
loong_add_test(test_ocp_qp_release SUFFIX .release
  SOURCES test_ocp_qp_oracle.cpp test_ocp_qp_properties.cpp test_ocp_qp_compile.cpp
          test_ocp_qp_recorded.cpp
  LIBS loong_qp_test_support_release loong_qp_record
  LABELS qp)
target_compile_definitions(test_ocp_qp_release PRIVATE
  LOONG_QP_RECORDED_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fixtures/recorded")
target_compile_definitions(test_ocp_qp_release PRIVATE LOONG_TEST_VARIANT="_release")
# test_ocp_qp_general_rows.cpp reads the cfg_gen.h instance's struct through ocp_qp.h.
target_include_directories(test_ocp_qp PRIVATE ${PROJECT_SOURCE_DIR}/templates/qp)
