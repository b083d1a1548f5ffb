# Simulator ground truth: PCD maps, worlds (point cloud, forest, time-critical), LiDAR model.
find_package(nanoflann REQUIRED)

add_library(loong_sim
  pcd.cpp
  world.cpp
  cylinder.cpp
  cylinder_world.cpp
  procedural_worlds.cpp
  point_cloud_world.cpp
  world_spec.cpp
  lidar.cpp
)
target_include_directories(loong_sim PUBLIC ${PROJECT_SOURCE_DIR}/runtime)
target_link_libraries(loong_sim PUBLIC Eigen3::Eigen loong_plot PRIVATE nanoflann::nanoflann)
loong_warnings(loong_sim)
