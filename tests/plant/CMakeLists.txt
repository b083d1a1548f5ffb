# Flight plant: closed-form rigid-body motion, motor lag, limits, delay, rate loop, noise, wind.
loong_add_test(plant_test
  SOURCES plant_dynamics_test.cpp plant_actuation_test.cpp plant_rate_loop_test.cpp
          plant_disturbance_test.cpp plant_failure_test.cpp mixer_test.cpp plant_fcu_test.cpp
  LIBS loong_plant
  LABELS plant)
# The independent rigid-body plant against the generated C models of the checked-in airframes.
loong_add_test(rigid_body_plant_test SOURCES rigid_body_plant_test.cpp
  LIBS loong_rigid_body_plant loong_airframe loong_default_solver_c racer_5inch_solver_c
  LABELS plant)
