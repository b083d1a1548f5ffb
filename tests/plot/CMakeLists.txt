loong_add_test(test_plot SOURCES test_plot.cpp LIBS loong_plot)
