loong_add_test(trajectory_tests
  SOURCES
    banded_lu_test.cpp
    minco_s3_test.cpp
    flatness_map_test.cpp
    arc_length_table_test.cpp
    time_allocation_test.cpp
    time_allocation_mlp_test.cpp
  LIBS loong_trajectory
  LABELS trajectory)
