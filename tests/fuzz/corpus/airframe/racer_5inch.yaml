# A 5-inch racing quad-X (about 0.75 kg, 220 mm motor-to-motor): lighter, stiffer, higher
# thrust-to-weight than the paper's platform.
name: racer_5inch
mass: 0.75                       # kg
inertia: [0.0025, 0.0025, 0.0045]  # kg m^2
drag: [0.4, 0.4, 0.6]            # 1/s
gravity: 9.81                    # m/s^2
rotors:                          # arm 0.11 m, diagonal X: 0.11/sqrt(2) = 0.0778 m
  - {position: [ 0.0778,  0.0778, 0.0], spin: cw,  thrust_min: 0.2, thrust_max: 8.0, torque_coeff: 0.015}
  - {position: [-0.0778,  0.0778, 0.0], spin: ccw, thrust_min: 0.2, thrust_max: 8.0, torque_coeff: 0.015}
  - {position: [-0.0778, -0.0778, 0.0], spin: cw,  thrust_min: 0.2, thrust_max: 8.0, torque_coeff: 0.015}
  - {position: [ 0.0778, -0.0778, 0.0], spin: ccw, thrust_min: 0.2, thrust_max: 8.0, torque_coeff: 0.015}
limits:
  body_rate_max: [12.0, 12.0, 3.0]   # rad/s
  thrust_rate_max: 300.0             # N/s per rotor
  progress_speed_max: 40.0           # m/s
  progress_accel_max: 60.0           # m/s^2
mpcc:
  horizon: 20
  dt: 0.03
  corridor_stages: 10
  corridor_rows: 16
  integrator: rk4
  integrator_steps: 2             # RK4 sub-steps per stage. One RK4 step of 0.03 s is 7.4e-7 off the exact
                                  # flow for this small inertia (issue 4 gates 1e-7); two are 4.8e-8. The
                                  # generated code composes the sub-steps at run time: its size is one step's
  weights: {contour: 30000, lag: 1000, progress: 500, body_rate: [1, 1, 1], thrust_rate: 0.02, progress_accel: 0.01}
