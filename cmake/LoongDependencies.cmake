# Every dependency comes from a Debian package; nothing is downloaded at build time.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(SUNDIALS REQUIRED CONFIG)
find_package(SuiteSparse REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
if(LOONG_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(LOONG_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()

# Short names for the SUNDIALS pieces we use (CVODE, serial vectors, dense and KLU solvers).
add_library(loong_sundials INTERFACE)
target_link_libraries(loong_sundials INTERFACE SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared
                      SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsoldense_shared
                      SUNDIALS::sunmatrixsparse_shared SUNDIALS::sunlinsolklu_shared SuiteSparse::klu)
