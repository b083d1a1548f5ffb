# Test suites: one subfolder per module, each with its own CMakeLists.txt using loong_add_test().
include(GoogleTest)

# loong_add_test(NAME SOURCES a.cpp b.cpp LIBS lib1 lib2 [LABELS l])
function(loong_add_test name)
  cmake_parse_arguments(T "" "SUFFIX" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE LOONG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             LOONG_BINARY_DIR="${PROJECT_BINARY_DIR}")
  loong_warnings(${name})
  # SUFFIX: the same test sources linked a second time (e.g. against a Release build of the
  # generated code) get distinct CTest names.
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_SUFFIX "${T_SUFFIX}"
                       PROPERTIES LABELS "${T_LABELS}")
endfunction()

loong_add_module_subdirectories()
