# Scenario runner of the reference simulator: trial loop (plant <-> controller, LiDAR, collision
# truth), missions and trial starts, flight metrics, the tracking test-double controller, the
# point-mass time bound and the flight report (JSON, SVG, Markdown).
add_library(loong_scenario
  mission.cpp
  sensed_cloud.cpp
  swept_collision.cpp
  flight_metrics.cpp
  scenario_runner.cpp
  tracking_controller.cpp
  point_mass_bound.cpp
  level_flight_bound.cpp
  flight_report.cpp
  failure_analysis.cpp
  failure_report.cpp
  polyline_reference.cpp
  collective_floor.cpp
  mpcc_controller.cpp
  terminal_braking.cpp
  attitude_agility.cpp
  frontend_reference.cpp
  observed_space.cpp
  cycle_profile_csv.cpp
  setpoint_shaper.cpp
)
target_include_directories(loong_scenario PUBLIC ${PROJECT_SOURCE_DIR}/runtime)
target_link_libraries(loong_scenario
  PUBLIC loong_plant loong_sim loong_corridor loong_frontend loong_plot loong_solver Eigen3::Eigen
         nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt)
loong_warnings(loong_scenario)
