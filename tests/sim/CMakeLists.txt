loong_add_test(test_sim_pcd SOURCES test_pcd.cpp LIBS loong_sim)
