# The CLI's argument parsers (cli/cli_io.cpp), compiled into the test: points and point lists.
loong_add_test(cli_io_test SOURCES cli_io_test.cpp ${PROJECT_SOURCE_DIR}/cli/cli_io.cpp
  LIBS Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json LABELS cli)
target_include_directories(cli_io_test PRIVATE ${PROJECT_SOURCE_DIR}/cli ${PROJECT_SOURCE_DIR}/runtime)
