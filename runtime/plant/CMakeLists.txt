# The reference flight plant: the generated C model integrated by CVODE between control ticks,
# with motor lag, thrust limits, a rate-loop FCU, command delay, estimate noise and wind.
# Headers are included as "plant/<name>.hpp".
add_library(loong_plant
  default_model.cpp
  gust_wind.cpp
  mixer.cpp
  plant.cpp
  plant_fcu.cpp
  sitl_fcu.cpp
  plant_model.cpp
  rate_controller.cpp
  state_noise.cpp
)
target_include_directories(loong_plant PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(loong_plant
  PUBLIC loong_reference loong_models loong_fcu Eigen3::Eigen
  PRIVATE loong_default_model_c)
loong_warnings(loong_plant)
