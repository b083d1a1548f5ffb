# Planning front end, part 3: minimum-jerk MINCO, flatness map, arc-length reference and time
# allocation (heuristic, the Ipopt min-time reference, and the MLP that learns from it).
add_library(loong_trajectory
  status.cpp
  piecewise_quintic.cpp
  banded_lu.cpp
  minco_s3.cpp
  flatness_map.cpp
  arc_length_table.cpp
  heuristic_time_allocation.cpp
  sampled_limits.cpp
  feasible_time_scaling.cpp
  min_time_allocation.cpp
  packed_dense_layer.cpp
  time_allocation_mlp.cpp
  time_allocation_weights.cpp
  time_allocation_dataset.cpp
  time_allocation_dataset_io.cpp
)
target_include_directories(loong_trajectory PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(loong_trajectory PUBLIC Eigen3::Eigen PRIVATE PkgConfig::IPOPT)
loong_warnings(loong_trajectory)
