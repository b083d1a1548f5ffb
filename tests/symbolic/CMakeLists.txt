loong_add_test(test_symbolic
  SOURCES test_expr.cpp test_ad.cpp test_emitter.cpp test_quadrotor_model.cpp
  LIBS loong_generator ${CMAKE_DL_LIBS})
target_compile_definitions(test_symbolic PRIVATE LOONG_CLI="$<TARGET_FILE:loong>")
add_dependencies(test_symbolic loong)
