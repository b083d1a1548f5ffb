loong_add_test(loong_mapping_voxel_map_test SOURCES sliding_voxel_map_test.cpp
               LIBS loong_mapping LABELS mapping)
loong_add_test(loong_mapping_traversal_test SOURCES voxel_traversal_test.cpp
               LIBS loong_mapping LABELS mapping)
loong_add_test(loong_mapping_astar_test SOURCES astar_planner_test.cpp
               LIBS loong_mapping LABELS mapping)
loong_add_test(loong_mapping_shortening_test SOURCES path_shortening_test.cpp
               LIBS loong_mapping LABELS mapping)
# Counts heap allocations inside the hot paths; its own executable because it replaces the
# global operator new.
loong_add_test(loong_mapping_no_alloc_test SOURCES no_allocation_test.cpp
               LIBS loong_mapping LABELS mapping)
