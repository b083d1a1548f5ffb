# Convex corridors: Seidel LP, Chebyshev centres, max-volume inscribed ellipsoids, CIRI inflation
# from line seeds, MPCC face selection and overlap waypoints.
add_library(loong_corridor
  polytope.cpp
  cloud_corridor.cpp
  seidel_lp.cpp
  chebyshev_center.cpp
  mvie.cpp
  face_selection.cpp
  ciri.cpp
  overlap_waypoint.cpp
  point_crop.cpp
  segment_clearance.cpp
  mission_seeds.cpp
)
target_include_directories(loong_corridor PUBLIC ${PROJECT_SOURCE_DIR}/runtime)
target_link_libraries(loong_corridor PUBLIC Eigen3::Eigen)
loong_warnings(loong_corridor)
