# A 7-inch long-range quad in "+" configuration (about 1.1 kg, arm 0.16 m, rotors on the body
# axes: nose, left, tail, right): an airframe none of the tests were written for, with a yaw
# authority and a roll/pitch allocation (one rotor pair per axis) unlike the X-frames.
name: quad_plus_7inch
mass: 1.1                          # kg
inertia: [0.012, 0.012, 0.021]     # kg m^2
drag: [0.3, 0.3, 0.45]             # 1/s
gravity: 9.81                      # m/s^2
rotors:                            # thrust-to-weight 4 * 7 N / 10.8 N = 2.6
  - {position: [ 0.16,  0.0,  0.0], spin: cw,  thrust_min: 0.1, thrust_max: 7.0, torque_coeff: 0.018}
  - {position: [ 0.0,   0.16, 0.0], spin: ccw, thrust_min: 0.1, thrust_max: 7.0, torque_coeff: 0.018}
  - {position: [-0.16,  0.0,  0.0], spin: cw,  thrust_min: 0.1, thrust_max: 7.0, torque_coeff: 0.018}
  - {position: [ 0.0,  -0.16, 0.0], spin: ccw, thrust_min: 0.1, thrust_max: 7.0, torque_coeff: 0.018}
limits:
  body_rate_max: [8.0, 8.0, 2.0]     # rad/s
  thrust_rate_max: 150.0             # N/s per rotor
  progress_speed_max: 30.0           # m/s
  progress_accel_max: 40.0           # m/s^2
mpcc:
  horizon: 20
  dt: 0.03
  corridor_stages: 10
  corridor_rows: 16
  integrator: euler
  integrator_steps: 2             # one RK4 step of 0.03 s is 1.2e-7 off the exact flow here (> 1e-7);
                                  # two sub-steps per stage (Euler and the RK4 check alike)
  weights: {contour: 30000, lag: 1000, progress: 400, body_rate: [1, 1, 1], thrust_rate: 0.01, progress_accel: 0.01}
