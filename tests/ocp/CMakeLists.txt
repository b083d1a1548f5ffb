loong_add_test(test_ocp
  SOURCES test_substitute.cpp test_integrator.cpp test_path_errors.cpp test_stage_functions.cpp
    test_substep_composition.cpp test_constraints.cpp
  LIBS loong_ocp ${CMAKE_DL_LIBS})
