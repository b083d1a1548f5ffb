# The one `loong` executable; each subcommand is one file cmd_<name>.cpp.
add_executable(loong main.cpp commands.cpp cli_io.cpp
  cmd_generate.cpp
  cmd_demo.cpp
  cmd_corridor.cpp
  cmd_plan.cpp
  cmd_train_timealloc.cpp
  cmd_bench.cpp
  cmd_sim.cpp
  cmd_validate.cpp
)
target_link_libraries(loong PRIVATE loong_generator loong_solver_codegen loong_solver loong_corridor loong_frontend loong_trajectory loong_sim loong_scenario loong_validation loong_airframe CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
# The shipped time-allocation MLP (loong bench / plan use it unless told otherwise).
target_compile_definitions(loong PRIVATE
  LOONG_TIMEALLOC_WEIGHTS="${PROJECT_SOURCE_DIR}/runtime/trajectory/weights/timealloc_mlp.bin")
loong_warnings(loong)
target_compile_definitions(loong PRIVATE
  LOONG_DEFAULT_AIRFRAME="${PROJECT_SOURCE_DIR}/airframes/default.yaml")

# Rewrites the checked-in generated code of the default airframe (the tests diff against it).
add_custom_target(regenerate
  COMMAND loong generate --airframe ${PROJECT_SOURCE_DIR}/airframes/default.yaml
          --out ${PROJECT_SOURCE_DIR}/generated/loong_default
  COMMAND loong generate --airframe ${PROJECT_SOURCE_DIR}/airframes/racer_5inch.yaml
          --out ${PROJECT_SOURCE_DIR}/generated/racer_5inch
  DEPENDS loong
  COMMENT "Regenerating generated/loong_default and generated/racer_5inch")
