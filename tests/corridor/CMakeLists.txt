loong_add_test(corridor_tests
  SOURCES seidel_lp_test.cpp mvie_test.cpp ciri_test.cpp overlap_waypoint_test.cpp
          super_map_test.cpp face_selection_test.cpp
  LIBS loong_corridor loong_sim
  LABELS corridor)
# Exact certificates against every raw point of the SUPER map (issue 16, item 8).
loong_add_test(corridor_exact_certificate_test
  SOURCES exact_certificate_test.cpp
  LIBS loong_corridor loong_sim loong_frontend loong_runtime_config loong_scenario loong_airframe
  LABELS corridor)
