# Planning front end: map -> A* -> shortening -> corridors -> waypoints -> time allocation ->
# MINCO -> arc-length MPCC reference, one cycle at a time.
add_library(loong_frontend
  front_end_config.cpp
  front_end_plan.cpp
  front_end.cpp
  cpu_timer.cpp
  polytope_slice.cpp
  mission_bench.cpp
)
target_include_directories(loong_frontend PUBLIC ${PROJECT_SOURCE_DIR}/runtime)
target_link_libraries(loong_frontend PUBLIC loong_mapping loong_corridor loong_trajectory Eigen3::Eigen)
loong_warnings(loong_frontend)
