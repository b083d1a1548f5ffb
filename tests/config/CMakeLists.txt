# Runtime configuration: the strict YAML reader, the shipped default file, the front-end config
# `loong sim` and `loong plan` share, and both commands end to end.
loong_add_test(runtime_config_test SOURCES runtime_config_test.cpp LIBS loong_runtime_config
  LABELS config)
loong_add_test(closed_loop_config_test SOURCES closed_loop_config_test.cpp
  LIBS loong_runtime_config loong_default_solver_c LABELS config)
# `loong sim --config` and `loong plan --config` (runs the executable).
loong_add_test(config_cli_test SOURCES config_cli_test.cpp LIBS loong_sim
  nlohmann_json::nlohmann_json LABELS config)
target_compile_definitions(config_cli_test PRIVATE LOONG_EXE="$<TARGET_FILE:loong>")
add_dependencies(config_cli_test loong)
