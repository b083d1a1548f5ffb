# Campaigns (issue 17): the campaign file reader and job expansion, and `loong campaign` end to
# end (one process, 2 local workers, GNU parallel; kill and resume; bad files); the corridor
# slices of the pictures (height slice, decimation, JSON).
loong_add_test(campaign_file_test SOURCES campaign_file_test.cpp
  LIBS loong_campaign loong_runtime_config LABELS campaign)
loong_add_test(campaign_cli_test SOURCES campaign_cli_test.cpp
  LIBS nlohmann_json::nlohmann_json LABELS campaign)
target_compile_definitions(campaign_cli_test PRIVATE LOONG_EXE="$<TARGET_FILE:loong>")
add_dependencies(campaign_cli_test loong)
loong_add_test(corridor_slice_test SOURCES corridor_slice_test.cpp
  LIBS loong_campaign loong_corridor LABELS campaign)
