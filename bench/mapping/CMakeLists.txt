# Front-end timings per control cycle: scan insertion, window sliding, box query, A*, shortening.
add_executable(loong_mapping_bench mapping_bench.cpp)
target_link_libraries(loong_mapping_bench PRIVATE loong_mapping)
target_compile_definitions(loong_mapping_bench PRIVATE
  LOONG_DEFAULT_PCD="${PROJECT_SOURCE_DIR}/../shared/data/maps/super_random_map_24_6635.pcd")
loong_warnings(loong_mapping_bench)
