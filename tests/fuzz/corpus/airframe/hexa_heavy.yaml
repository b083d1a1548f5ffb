# A 2.5 kg hexarotor (arm 0.25 m, rotors every 60 degrees starting at the nose, alternating
# spin): slower, with six rotors, so the generated solver has 21 states and 7 inputs.
name: hexa_heavy
mass: 2.5                        # kg
inertia: [0.09, 0.09, 0.16]      # kg m^2
drag: [0.35, 0.35, 0.5]          # 1/s
gravity: 9.81                    # m/s^2
rotors:                          # positions 0.25 m * (cos, sin) of 0, 60, ..., 300 degrees
  - {position: [ 0.25,   0.0,      0.0], spin: cw,  thrust_min: 0.0, thrust_max: 10.0, torque_coeff: 0.016}
  - {position: [ 0.125,  0.216506, 0.0], spin: ccw, thrust_min: 0.0, thrust_max: 10.0, torque_coeff: 0.016}
  - {position: [-0.125,  0.216506, 0.0], spin: cw,  thrust_min: 0.0, thrust_max: 10.0, torque_coeff: 0.016}
  - {position: [-0.25,   0.0,      0.0], spin: ccw, thrust_min: 0.0, thrust_max: 10.0, torque_coeff: 0.016}
  - {position: [-0.125, -0.216506, 0.0], spin: cw,  thrust_min: 0.0, thrust_max: 10.0, torque_coeff: 0.016}
  - {position: [ 0.125, -0.216506, 0.0], spin: ccw, thrust_min: 0.0, thrust_max: 10.0, torque_coeff: 0.016}
limits:
  body_rate_max: [6.0, 6.0, 1.0]     # rad/s
  thrust_rate_max: 150.0             # N/s per rotor
  progress_speed_max: 25.0           # m/s
  progress_accel_max: 30.0           # m/s^2
mpcc:
  horizon: 20
  dt: 0.03
  corridor_stages: 10
  corridor_rows: 16
  integrator: euler
  weights: {contour: 20000, lag: 1000, progress: 300, body_rate: [1, 1, 1], thrust_rate: 0.01, progress_accel: 0.01}
