# Scenario runner: point-mass bound, flight metrics, trial endings, mission checks, sensed cloud.
loong_add_test(scenario_bound_test SOURCES point_mass_bound_test.cpp level_flight_bound_test.cpp
  terminal_braking_test.cpp attitude_agility_test.cpp collective_floor_test.cpp
  LIBS loong_scenario
  LABELS scenario)
loong_add_test(scenario_metrics_test SOURCES flight_metrics_test.cpp cycle_profile_csv_test.cpp
  LIBS loong_scenario
  LABELS scenario)
loong_add_test(scenario_runner_test SOURCES scenario_runner_test.cpp sensed_cloud_test.cpp
  setpoint_shaper_test.cpp LIBS loong_scenario LABELS scenario)
# Front-end reference glue: flight band rows, observed-space limit.
loong_add_test(scenario_frontend_reference_test SOURCES frontend_reference_test.cpp
  LIBS loong_scenario LABELS scenario)
# Closed loop with the generated MPCC (compiled at run time from the default airframe).
loong_add_test(scenario_mpcc_test SOURCES mpcc_mission_test.cpp LIBS loong_scenario
  LABELS "scenario;long")
# `loong sim` end to end (runs the executable).
loong_add_test(scenario_sim_cli_test SOURCES sim_cli_test.cpp LIBS loong_sim
  nlohmann_json::nlohmann_json LABELS scenario)
target_compile_definitions(scenario_sim_cli_test PRIVATE LOONG_EXE="$<TARGET_FILE:loong>")
add_dependencies(scenario_sim_cli_test loong)
# The SUPER-map failing state: braking from full forward tilt for an observed-space end.
loong_add_test(scenario_mpcc_braking_test SOURCES mpcc_braking_test.cpp LIBS loong_scenario
  LABELS scenario)
# Failure analysis: cause rule, tilt, per-trial failure record, failure pictures.
loong_add_test(scenario_failure_test SOURCES failure_analysis_test.cpp LIBS loong_scenario
  fmt::fmt LABELS scenario)
# Body-rate flight through the rate-loop FCU model, and software in the loop: the MPCC over
# MSP/TCP and MAVLink/UDP into the simulator playing the FCU.
loong_add_test(scenario_sitl_test SOURCES sitl_flight_test.cpp body_rate_flight_test.cpp
  LIBS loong_scenario
  LABELS "scenario;long")
# `loong fcu-bridge` end to end (runs the executable).
loong_add_test(scenario_fcu_bridge_cli_test SOURCES fcu_bridge_cli_test.cpp LIBS loong_fcu
  nlohmann_json::nlohmann_json LABELS scenario)
target_compile_definitions(scenario_fcu_bridge_cli_test PRIVATE LOONG_EXE="$<TARGET_FILE:loong>")
add_dependencies(scenario_fcu_bridge_cli_test loong)
