loong_add_test(test_sim_pcd SOURCES test_pcd.cpp LIBS loong_sim)
loong_add_test(test_sim_cylinder SOURCES test_cylinder.cpp test_cylinder_world.cpp LIBS loong_sim)
loong_add_test(test_sim_point_cloud_world SOURCES test_point_cloud_world.cpp LIBS loong_sim)
loong_add_test(test_sim_world_spec SOURCES test_world_spec.cpp LIBS loong_sim)
