# The generated SQP-RTI solver, loaded through runtime/solver (generated + compiled at test time
# from the airframe files, so every shipped airframe is exercised).
loong_add_test(test_sqp_rti SOURCES test_sqp_rti.cpp LIBS loong_solver loong_airframe)
loong_add_test(test_solver_allocations SOURCES test_solver_allocations.cpp LIBS loong_jit)
