# `loong validate` end to end on the shipped airframes, its failure reporting and mutation tests
# (a perturbed generated copy must fail against the fresh reference).
loong_add_test(validation_airframes_test
  SOURCES validate_airframes_test.cpp
  LIBS loong_validation fmt::fmt
  LABELS validation)
loong_add_test(validation_mutation_test
  SOURCES validate_mutation_test.cpp
  LIBS loong_validation
  LABELS validation)
loong_add_test(validation_nlp_functions_test
  SOURCES nlp_functions_test.cpp
  LIBS loong_validation
  LABELS validation)
loong_add_test(validation_qp_kkt_check_test
  SOURCES qp_kkt_check_test.cpp
  LIBS loong_validation
  LABELS validation)
loong_add_test(validation_nlp_stage_composition_test
  SOURCES nlp_stage_composition_test.cpp
  LIBS loong_validation
  LABELS validation)
loong_add_test(validation_rk4_sub_steps_test
  SOURCES rk4_sub_steps_test.cpp
  LIBS loong_validation
  LABELS validation)
loong_add_test(validation_generated_folder_check_test
  SOURCES generated_folder_check_test.cpp
  LIBS loong_validation
  LABELS validation)
