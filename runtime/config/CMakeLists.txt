# Runtime configuration: the YAML file of closed-loop settings (strict reader, defaults = the CLI's)
# and its translation into the front-end, LiDAR and solver-shape configs `loong sim` and
# `loong plan` share.
add_library(loong_runtime_config
  yaml_reader.cpp
  runtime_config.cpp
  closed_loop_config.cpp
  frontend_config_json.cpp
)
target_include_directories(loong_runtime_config PUBLIC ${PROJECT_SOURCE_DIR}/runtime)
target_link_libraries(loong_runtime_config
  PUBLIC loong_scenario loong_airframe loong_sim yaml-cpp nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt)
loong_warnings(loong_runtime_config)
