loong_add_test(corridor_tests
  SOURCES seidel_lp_test.cpp mvie_test.cpp ciri_test.cpp overlap_waypoint_test.cpp
          super_map_test.cpp face_selection_test.cpp
  LIBS loong_corridor loong_sim
  LABELS corridor)
