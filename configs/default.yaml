# loong runtime configuration: the closed-loop settings `loong sim` flies and `loong plan` plans
# with (`--config FILE`). Every value below is the built-in default; a file may list only the keys
# it changes. Command-line flags override the file. Keys and checks: runtime/config/README.md.
vehicle:
  robot_radius: 0.2          # m, (0, 2]: collision truth and the corridor's robot sphere (--robot-radius)
sensor:
  lidar: generic360          # generic360 (paper's simulated LiDAR) | mid360 | uniform | off (--lidar)
  resolution_deg: 0.3        # deg, [0.1, 10]: generic360 angular resolution (--lidar-resolution)
frontend:
  window: 90.0               # m, (1, 500]: horizontal edge of the sliding map window (--window)
  clearance_margin: 0.1      # m, [0, 2]: corridor radius beyond robot + half a voxel (--clearance-margin)
  flight_band: [1.0, 3.5]    # m, [z_min, z_max], z_min < z_max: height band of the robot centre (--flight-band)
  observed_limit: true       # the path ends before unobserved space (false: --no-observed-limit)
  path_visibility: true      # path samples the sensor saw through to count as observed
  mapping_thread: true       # map insertion off the control cycle, used from the next cycle
  map_keep_first: true       # a map voxel keeps its first return (false: the latest; --map-keep-latest)
  search_nodes: 20000        # [100, 1e6] A* nodes per cycle (past it: the path to the voxel nearest the goal)
  time_allocation: heuristic # heuristic | mlp (the shipped network; plan: --weights FILE)
  trajectory_reuse: true     # A* starts from p_G of the last MPCC solution (false: Table II ablation)
  waypoints: chebyshev_center # chebyshev_center (of the corridor overlap) | seed_overlap_midpoint (ablation)
  allocation:
    max_speed: 20.0          # m/s, (0, 100]: heuristic segment durations
    max_acceleration: 15.0   # m/s^2, (0, 100]: heuristic segment durations
  path_clearance:            # A* prefers open space: step cost x (1 + penalty) near obstacles
    distance: 0.3            # m, [0, 5]: beyond the map inflation (0: off)
    penalty: 0.5             # [0, 100]: extra step cost there
controller:
  kind: mpcc                 # mpcc | tracking (--controller)
  reference: straight        # straight | frontend (--reference)
  braking_eta: 0.95          # (0, 1]: fraction of the level-flight deceleration braking plans with (--braking-eta)
  tilt_max_deg: 85.0         # deg, (0, 180]: MPCC tilt bound on the soft-row stages, 180 none (--tilt-max)
  collective_floor: true     # MPCC collective >= what stops the largest roll/pitch rate within its horizon (airframes without limits.collective_thrust)
  cruise_speed: 5.0          # m/s, (0, 100]: tracking controller only (--cruise-speed)
trial:
  time_limit: 30.0           # s, (0, 3600]: per trial (--time-limit)
  goal_radius: 1.0           # m, (0, 100]: arrival radius (--goal-radius)
  goal_speed: 1.0            # m/s, (0, 100]: arrival speed bound (--goal-speed)
