# Flight plant: closed-form rigid-body motion, motor lag, limits, delay, rate loop, noise, wind.
loong_add_test(plant_test
  SOURCES plant_dynamics_test.cpp plant_actuation_test.cpp plant_rate_loop_test.cpp
          plant_disturbance_test.cpp plant_failure_test.cpp mixer_test.cpp plant_fcu_test.cpp
  LIBS loong_plant
  LABELS plant)
