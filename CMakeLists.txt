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

include(LoongCompilerOptions)
include(LoongDependencies)

enable_testing()

add_subdirectory(generator)
add_subdirectory(generated)
add_subdirectory(runtime)
add_subdirectory(cli)
if(LOONG_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(LOONG_BUILD_TESTS)
  add_subdirectory(tests)
endif()
