cmake_minimum_required(VERSION 3.25)
project(loong VERSION 0.1.0 LANGUAGES C CXX)

# One build for the generator, the runtime, the tests and the benchmarks.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

option(LOONG_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LOONG_BUILD_TESTS "Build the GoogleTest suites" ON)
option(LOONG_BUILD_BENCH "Build the benchmarks" ON)
# A separate, small clang build of the input readers and their libFuzzer targets only
# (tests/fuzz; scripts/test.sh configures it in build/fuzz, scripts/fuzz.sh runs long campaigns).
option(LOONG_FUZZ "Build only the libFuzzer targets (clang)" OFF)

include(LoongCompilerOptions)
include(LoongDependencies)
include(LoongAddSolver)

enable_testing()

if(LOONG_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()

add_subdirectory(generator)
add_subdirectory(generated)
add_subdirectory(runtime)
add_subdirectory(cli)
add_subdirectory(examples)
if(LOONG_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(LOONG_BUILD_TESTS)
  add_subdirectory(tests)
endif()

# Package export: after `cmake --install`, find_package(loong) gives loong::loong and
# loong_add_solver() to embedders.
include(CMakePackageConfigHelpers)
install(TARGETS loong EXPORT loongTargets RUNTIME DESTINATION bin)
install(EXPORT loongTargets NAMESPACE loong:: DESTINATION lib/cmake/loong)
configure_package_config_file(cmake/loongConfig.cmake.in ${PROJECT_BINARY_DIR}/loongConfig.cmake
                              INSTALL_DESTINATION lib/cmake/loong)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/loongConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/loongConfig.cmake ${PROJECT_BINARY_DIR}/loongConfigVersion.cmake
              cmake/LoongAddSolver.cmake DESTINATION lib/cmake/loong)
install(DIRECTORY generated/ DESTINATION share/loong/generated)
install(DIRECTORY airframes/ DESTINATION share/loong/airframes)
install(DIRECTORY configs/ DESTINATION share/loong/configs)
install(FILES runtime/trajectory/weights/timealloc_mlp.bin DESTINATION share/loong/weights)
