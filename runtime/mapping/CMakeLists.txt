# Local voxel map, A* and path shortening: the first stage of the planning front end.
add_library(loong_mapping
  src/local_map_config.cpp
  src/sliding_voxel_map.cpp
  src/line_of_sight.cpp
  src/astar_planner.cpp
  src/path_shortening.cpp)
target_include_directories(loong_mapping PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(loong_mapping PUBLIC Eigen3::Eigen)
loong_warnings(loong_mapping)
