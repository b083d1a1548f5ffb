# Fuzzing of every reader of user input (issue 16): one libFuzzer target per reader,
# fuzz_<name>.cpp defining LLVMFuzzerTestOneInput, and its seed corpus in corpus/<name>/ (the
# seeds plus every input that once crashed a reader, kept as regressions).
#
# Two builds use this file:
# - the main test build (GCC, Debug + ASan/UBSan): fuzz_replay_<name> runs the target on every
#   file of its corpus without libFuzzer (test fuzz_replay.<name>), linking the real libraries;
# - the fuzz build (-DLOONG_FUZZ=ON, clang, build/fuzz): the readers' sources compiled again with
#   -fsanitize=fuzzer-no-link,address,undefined and the libFuzzer binaries fuzz_<name>, with a
#   bounded smoke run of each (test fuzz_smoke.<name>: LOONG_FUZZ_SMOKE_RUNS executions from
#   the seed corpus, fixed seed, at most LOONG_FUZZ_SMOKE_SECONDS). Long runs: scripts/fuzz.sh NAME [SECONDS].
set(LOONG_FUZZ_TARGETS airframe pcd world_spec point weights dataset runtime_config msp mavlink
    fcu_endpoint)
set(_corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
set(_gen ${PROJECT_SOURCE_DIR}/generator)
set(_rt ${PROJECT_SOURCE_DIR}/runtime)

if(NOT LOONG_FUZZ)
  set(_libs_airframe loong_airframe)
  set(_libs_pcd loong_sim)
  set(_libs_world_spec loong_sim)
  set(_libs_point loong_cli_io)
  set(_libs_weights loong_trajectory)
  set(_libs_dataset loong_trajectory)
  set(_libs_runtime_config loong_runtime_config)
  set(_libs_msp loong_fcu)
  set(_libs_mavlink loong_fcu)
  set(_libs_fcu_endpoint loong_cli_io)
  add_library(fuzz_replay_main OBJECT replay_main.cpp)
  loong_warnings(fuzz_replay_main)
  foreach(_t IN LISTS LOONG_FUZZ_TARGETS)
    add_executable(fuzz_replay_${_t} fuzz_${_t}.cpp $<TARGET_OBJECTS:fuzz_replay_main>)
    target_link_libraries(fuzz_replay_${_t} PRIVATE ${_libs_${_t}})
    target_include_directories(fuzz_replay_${_t} PRIVATE ${PROJECT_SOURCE_DIR}/cli ${_rt} ${_gen})
    loong_warnings(fuzz_replay_${_t})
    add_test(NAME fuzz_replay.${_t} COMMAND fuzz_replay_${_t} ${_corpus}/${_t})
    set_tests_properties(fuzz_replay.${_t} PROPERTIES LABELS fuzz)
  endforeach()
  return()
endif()

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "LOONG_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()
find_package(nanoflann REQUIRED)
set(LOONG_FUZZ_SMOKE_RUNS 20000 CACHE STRING "Executions of each fuzz_smoke.<name> test")
# ... or fewer on a loaded machine: each smoke run also stops after this many seconds.
set(LOONG_FUZZ_SMOKE_SECONDS 30 CACHE STRING "Time cap of each fuzz_smoke.<name> test")
add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                    -fno-omit-frame-pointer -g -O1)

# The readers, from their sources (only what each one needs, so this build stays small).
add_library(fuzz_lib_airframe STATIC
  ${_gen}/airframe/airframe.cpp ${_gen}/models/quadrotor.cpp
  ${_gen}/symbolic/expr.cpp ${_gen}/symbolic/matrix.cpp ${_gen}/symbolic/function.cpp
  ${_gen}/symbolic/eval.cpp ${_gen}/symbolic/ad.cpp ${_gen}/symbolic/substitute.cpp)
target_include_directories(fuzz_lib_airframe PUBLIC ${_gen})
target_link_libraries(fuzz_lib_airframe PUBLIC Eigen3::Eigen yaml-cpp fmt::fmt)

add_library(fuzz_lib_sim STATIC
  ${_rt}/sim/pcd.cpp ${_rt}/plot/atomic_file.cpp ${_rt}/sim/world_spec.cpp
  ${_rt}/sim/procedural_worlds.cpp ${_rt}/sim/cylinder_world.cpp ${_rt}/sim/cylinder.cpp
  ${_rt}/sim/world.cpp ${_rt}/sim/point_cloud_world.cpp)
target_include_directories(fuzz_lib_sim PUBLIC ${_rt})
target_link_libraries(fuzz_lib_sim PUBLIC Eigen3::Eigen PRIVATE nanoflann::nanoflann)

add_library(fuzz_lib_config STATIC ${_rt}/config/yaml_reader.cpp ${_rt}/config/runtime_config.cpp)
target_include_directories(fuzz_lib_config PUBLIC ${_rt})
target_link_libraries(fuzz_lib_config PUBLIC yaml-cpp fmt::fmt)

add_library(fuzz_lib_weights STATIC
  ${_rt}/trajectory/time_allocation_weights.cpp ${_rt}/trajectory/time_allocation_mlp.cpp
  ${_rt}/trajectory/packed_dense_layer.cpp ${_rt}/trajectory/status.cpp
  ${_rt}/trajectory/time_allocation_dataset_io.cpp)
target_include_directories(fuzz_lib_weights PUBLIC ${_rt})
target_link_libraries(fuzz_lib_weights PUBLIC Eigen3::Eigen)

add_library(fuzz_lib_cli STATIC ${PROJECT_SOURCE_DIR}/cli/cli_io.cpp)
target_include_directories(fuzz_lib_cli PUBLIC ${PROJECT_SOURCE_DIR}/cli ${_rt})
target_link_libraries(fuzz_lib_cli PUBLIC Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json)

# The FCU link's readers (MSP, MAVLink) and `fcu-bridge --endpoint` (with the serial
# transport's baud table).
set(_fcu ${_rt}/fcu)
add_library(fuzz_lib_fcu STATIC
  ${_fcu}/msp_frame.cpp ${_fcu}/msp_messages.cpp ${_fcu}/mavlink_frame.cpp
  ${_fcu}/mavlink_messages.cpp ${_fcu}/serial_transport.cpp ${_fcu}/fd_stream.cpp
  ${_fcu}/transport.cpp ${_fcu}/socket_util.cpp ${PROJECT_SOURCE_DIR}/cli/fcu_endpoint.cpp)
target_include_directories(fuzz_lib_fcu PUBLIC ${_rt} ${PROJECT_SOURCE_DIR}/cli)

set(_libs_airframe fuzz_lib_airframe)
set(_libs_pcd fuzz_lib_sim)
set(_libs_world_spec fuzz_lib_sim)
set(_libs_point fuzz_lib_cli)
set(_libs_weights fuzz_lib_weights)
set(_libs_dataset fuzz_lib_weights)
set(_libs_runtime_config fuzz_lib_config)
set(_libs_msp fuzz_lib_fcu)
set(_libs_mavlink fuzz_lib_fcu)
set(_libs_fcu_endpoint fuzz_lib_fcu)
foreach(_t IN LISTS LOONG_FUZZ_TARGETS)
  add_executable(fuzz_${_t} fuzz_${_t}.cpp)
  target_link_libraries(fuzz_${_t} PRIVATE ${_libs_${_t}})
  target_link_options(fuzz_${_t} PRIVATE -fsanitize=fuzzer,address,undefined)
  loong_warnings(fuzz_${_t})
  # New inputs go to a scratch folder (libFuzzer writes into its first corpus folder), emptied
  # first so that every run starts from the checked-in seeds alone.
  set(_scratch ${CMAKE_CURRENT_BINARY_DIR}/smoke_corpus/${_t})
  add_test(NAME fuzz_smoke.${_t}
           COMMAND sh -c "rm -rf \"$1\" && mkdir -p \"$1\" && exec \"$2\" \"$1\" \"$3\" -runs=$4 -max_total_time=$5 -seed=1 -max_len=4096 -timeout=10 -rss_limit_mb=2048 -artifact_prefix=\"$1/\""
                   _ ${_scratch} $<TARGET_FILE:fuzz_${_t}> ${_corpus}/${_t} ${LOONG_FUZZ_SMOKE_RUNS}
                   ${LOONG_FUZZ_SMOKE_SECONDS})
  set_tests_properties(fuzz_smoke.${_t} PROPERTIES LABELS fuzz TIMEOUT 600)
endforeach()
