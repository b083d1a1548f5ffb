# `cmake --install` into a scratch prefix, then a separate C-only project uses find_package(loong)
# and loong_add_solver() to generate, build and run code for airframes/racer_5inch.yaml.
set(_prefix ${PROJECT_BINARY_DIR}/test-scratch/install/prefix)
set(_build ${PROJECT_BINARY_DIR}/test-scratch/install/consumer)
add_test(NAME install_find_package
  COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0 sh -c
    "rm -rf '${_prefix}' '${_build}' && \
     '${CMAKE_COMMAND}' --install '${PROJECT_BINARY_DIR}' --prefix '${_prefix}' >/dev/null && \
     '${CMAKE_COMMAND}' -S '${CMAKE_CURRENT_SOURCE_DIR}/fixtures/consumer' -B '${_build}' -DCMAKE_PREFIX_PATH='${_prefix}' \
       -DAIRFRAME='${_prefix}/share/loong/airframes/racer_5inch.yaml' >/dev/null && \
     '${CMAKE_COMMAND}' --build '${_build}' >/dev/null && '${_build}/consumer'")
# The installed executable takes its shipped data (MLP weights, default airframe) from the
# prefix, not from the source tree it was built in.
add_test(NAME install_shipped_files
  COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0 sh -c
    "'${_prefix}/bin/loong' plan --help | grep -F '${_prefix}/share/loong/weights/timealloc_mlp.bin'")
set_tests_properties(install_shipped_files PROPERTIES DEPENDS install_find_package)
