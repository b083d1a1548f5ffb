# The argument parsers (points, point lists) and JSON helpers, shared with their tests and the
# point-parser fuzz target.
add_library(loong_cli_io STATIC cli_io.cpp fcu_endpoint.cpp)
target_include_directories(loong_cli_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/runtime)
target_link_libraries(loong_cli_io PUBLIC Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json loong_fcu)
loong_warnings(loong_cli_io)

# The one `loong` executable; each subcommand is one file cmd_<name>.cpp.
add_executable(loong main.cpp commands.cpp shipped_files.cpp
  cmd_generate.cpp
  cmd_demo.cpp
  cmd_corridor.cpp
  cmd_plan.cpp
  cmd_train_timealloc.cpp
  cmd_bench.cpp
  cmd_sim.cpp
  cmd_validate.cpp
  cmd_fcu_bridge.cpp
  cmd_campaign.cpp
)
target_link_libraries(loong PRIVATE loong_campaign loong_cli_io loong_runtime_config loong_generator loong_solver_codegen loong_solver loong_corridor loong_frontend loong_trajectory loong_sim loong_scenario loong_validation loong_airframe CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
loong_warnings(loong)
# The build tree's fallback for the shipped data files (cli/shipped_files.cpp); an installed
# executable uses <prefix>/share/loong instead.
target_compile_definitions(loong PRIVATE LOONG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Rewrites the checked-in generated code of the default airframe (the tests diff against it).
add_custom_target(regenerate
  COMMAND loong generate --airframe ${PROJECT_SOURCE_DIR}/airframes/default.yaml
          --out ${PROJECT_SOURCE_DIR}/generated/loong_default
  COMMAND loong generate --airframe ${PROJECT_SOURCE_DIR}/airframes/racer_5inch.yaml
          --out ${PROJECT_SOURCE_DIR}/generated/racer_5inch
  DEPENDS loong
  COMMENT "Regenerating generated/loong_default and generated/racer_5inch")
