loong_add_test(frontend_tests
  SOURCES front_end_synthetic_test.cpp front_end_super_map_test.cpp polytope_slice_test.cpp
    front_end_mlp_test.cpp mission_bench_test.cpp
  LIBS loong_frontend loong_sim
  LABELS frontend)
