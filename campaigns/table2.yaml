# The LOONG paper's Table II: ablations in the time-critical task. As in the README and
# scripts/campaigns.sh, the task is flown on the SUPER benchmark map (0,-50,1.5) -> (0,50,1.5),
# 10 trials with seeded start perturbations (2 m, 10 deg), the paper's simulated LiDAR, the
# front end on the sensed map, f_max 33 m/s^2 (airframes/default.yaml).
#   loong campaign run campaigns/table2.yaml --out out/table2 --workers 2
# Paths are relative to this file's folder.
campaign: table2
title: "Table II: ablation studies in the time-critical task (SUPER map)"
scenarios:
  - name: super
    label: "time-critical task (SUPER map)"
    world: "map:../../shared/data/maps/super_random_map_24_6635.pcd"
    start: [0, -50, 1.5]
    goal: [0, 50, 1.5]
    trials: 10
    seed: 1
    time_limit: 20
configurations:
  - name: default
    label: "Default (G=10)"
    airframe: ../airframes/default.yaml
    runtime: &frontend
      controller: {reference: frontend}
  - name: g1
    label: "G=1"
    airframe: ../airframes/default.yaml
    runtime: *frontend
    corridor_stages: 1          # regenerated solver (cached by its generated code)
  - name: g20
    label: "G=N=20"
    airframe: ../airframes/default.yaml
    runtime: *frontend
    corridor_stages: 20
  - name: no_reuse
    label: "w.o. trajectory reuse"
    airframe: ../airframes/default.yaml
    runtime: *frontend
    trajectory_reuse: false     # A* from the vehicle every cycle, not from p_G of the last MPCC solution
  - name: no_sfc_intersection
    label: "w.o. passing SFC intersection"
    airframe: ../airframes/default.yaml
    runtime: *frontend
    waypoints: seed_overlap_midpoint   # waypoints on the seed path's chord in the overlap, not its Chebyshev centre
rows:
  - {scenario: super, configuration: default,
     paper: {successes: 10, trials: 10, avg_speed: 26.89, avg_peak_speed: 42.77, avg_flight_time: 3.72}}
  - {scenario: super, configuration: g1,
     paper: {successes: 6, trials: 10, avg_speed: 26.61, avg_peak_speed: 40.46, avg_flight_time: 3.76}}
  - {scenario: super, configuration: g20,
     paper: {successes: 5, trials: 10, avg_speed: 18.24, avg_peak_speed: 29.76, avg_flight_time: 5.56}}
  - {scenario: super, configuration: no_reuse,
     paper: {successes: 2, trials: 10, avg_speed: 26.92, avg_peak_speed: 45.41, avg_flight_time: 3.71}}
  - {scenario: super, configuration: no_sfc_intersection,
     paper: {successes: 1, trials: 10, avg_speed: 24.65, avg_peak_speed: 37.88, avg_flight_time: 4.05}}
