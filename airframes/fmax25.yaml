# The LOONG paper's platform (Table I) at the thrust limit of its comparison runs (Table III):
# collective 25 m/s^2 instead of 33. Units in comments. Every key is required.
name: loong_fmax25               # C identifier, prefix of every generated symbol
mass: 1.55                       # kg
inertia: [0.050, 0.053, 0.062]   # kg m^2, diagonal (or a 3x3 nested list)
drag: [0.3, 0.3, 0.5]            # 1/s, body-frame linear drag D = diag(dx, dy, dz)
gravity: 9.81                    # m/s^2
# X-quad, arm l = 0.1125 m (rotors at l/sqrt(2) on each axis), c_tau = 0.02 m. Order and spins
# reproduce the paper's torque map exactly:
#   tau_x = l/sqrt2 (f1 + f2 - f3 - f4), tau_y = l/sqrt2 (-f1 + f2 + f3 - f4), tau_z = c (f1 - f2 + f3 - f4).
# thrust_max = 25 m/s^2 * 1.55 kg / 4 = 9.6875 N (collective limit 25 m/s^2 split evenly).
# Body frame: x forward, y left, z up. spin: direction of the propeller seen from above.
rotors:
  - {position: [ 0.0795495128834866,  0.0795495128834866, 0.0], spin: cw,  thrust_min: 0.0, thrust_max: 9.6875, torque_coeff: 0.02}
  - {position: [-0.0795495128834866,  0.0795495128834866, 0.0], spin: ccw, thrust_min: 0.0, thrust_max: 9.6875, torque_coeff: 0.02}
  - {position: [-0.0795495128834866, -0.0795495128834866, 0.0], spin: cw,  thrust_min: 0.0, thrust_max: 9.6875, torque_coeff: 0.02}
  - {position: [ 0.0795495128834866, -0.0795495128834866, 0.0], spin: ccw, thrust_min: 0.0, thrust_max: 9.6875, torque_coeff: 0.02}
limits:
  body_rate_max: [10.0, 10.0, 0.3]   # rad/s, symmetric (paper: w_max)
  thrust_rate_max: 200.0             # N/s per rotor, symmetric: 0 -> f_max in 64 ms, well above motor bandwidth needs at 100 Hz
  progress_speed_max: 50.0           # m/s, v_theta upper bound (the paper's flights peak at 42.8 m/s)
  progress_accel_max: 60.0           # m/s^2, symmetric; above the 33 m/s^2 thrust limit so thrust, not this, binds
mpcc:
  horizon: 20                        # N (paper)
  dt: 0.03                           # s (paper)
  corridor_stages: 10                # G (paper)
  corridor_rows: 16                  # m_max half-spaces per corridor stage
  integrator: euler                  # euler (paper's discretisation) or rk4
  weights:
    contour: 30000                   # q_c (paper)
    lag: 1000                        # q_l: keeps theta consistent with position so the path linearisation holds
    progress: 500                    # mu (paper)
    body_rate: [1, 1, 1]             # Q_w: small, penalises only needless rotation
    thrust_rate: 0.01                # R_df: regularises rotor thrust rates (N/s), keeps the QP strictly convex
    progress_accel: 0.01             # R_dv: regularises progress acceleration
