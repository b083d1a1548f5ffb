loong_add_test(test_airframe SOURCES test_airframe.cpp LIBS loong_airframe)
