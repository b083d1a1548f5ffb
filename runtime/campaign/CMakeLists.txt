# Campaigns (issue 17): the campaign file (scenarios x configurations -> one `loong sim` job per
# trial), the output folder's manifest and results, the merged tables and the pictures.
add_library(loong_campaign
  campaign_file.cpp
  campaign_results.cpp
  campaign_pictures.cpp
  corridor_slice.cpp
)
target_include_directories(loong_campaign PUBLIC ${PROJECT_SOURCE_DIR}/runtime)
target_link_libraries(loong_campaign
  PUBLIC loong_runtime_config loong_corridor nlohmann_json::nlohmann_json Eigen3::Eigen
  PRIVATE loong_airframe loong_sim loong_plot yaml-cpp fmt::fmt)
loong_warnings(loong_campaign)
