# Runtime configuration: the strict YAML reader, the shipped default file, the front-end config
# `loong sim` and `loong plan` share (both commands end to end: config_cli_test).
loong_add_test(runtime_config_test SOURCES runtime_config_test.cpp LIBS loong_runtime_config
  LABELS config)
loong_add_test(closed_loop_config_test SOURCES closed_loop_config_test.cpp
  LIBS loong_runtime_config loong_default_solver_c LABELS config)
