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

# The independent rigid-body model (Newton-Euler in Eigen, written apart from the symbolic model):
# the yardstick of the generated model and, with PlantMismatch, a vehicle unlike the controller's.
add_library(loong_rigid_body_plant rigid_body_plant.cpp)
target_include_directories(loong_rigid_body_plant PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(loong_rigid_body_plant PUBLIC loong_models Eigen3::Eigen)
loong_warnings(loong_rigid_body_plant)
