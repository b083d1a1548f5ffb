# The LOONG paper's Table III, LOONG's rows: the time-critical task at f_max 25 m/s^2 (the SUPER
# benchmark map as in table2.yaml, airframes/fmax25.yaml) and the cluttered forest (60 x 60 m,
# trees 4.5-5 m, each trial its own forest seed and its own start and goal on opposite sides, 32 m
# from the centre: the rule of scripts/campaigns.sh) at v_theta,max 25 m/s ("high-speed") and
# 8 m/s ("dense"), the speed cap compiled into the solver (a derived airframe, cached).
#   loong campaign run campaigns/table3.yaml --out out/table3 --workers 2
campaign: table3
title: "Table III: LOONG in simulation (time-critical task at f_max 25; cluttered forest)"
scenarios:
  - name: super
    label: "time-critical task (SUPER map)"
    world: "map:../../shared/data/maps/super_random_map_24_6635.pcd"
    start: [0, -50, 1.5]
    goal: [0, 50, 1.5]
    trials: 10
    seed: 1
    time_limit: 20
  - name: forest
    label: "cluttered forest 60 x 60 m"
    world: "forest:seed={trial_seed},size=60x60,height=4.5-5"
    start_goal: {rule: opposite_sides, centre: [0, 0], radius: 32, height: 1.5}
    trials: 10
    seed: 1
    time_limit: 30
configurations:
  - name: fmax25
    label: "LOONG, f_max 25"
    airframe: ../airframes/fmax25.yaml
    runtime: &frontend
      controller: {reference: frontend}
  - name: high_speed
    label: "LOONG high-speed (v_theta,max 25)"
    airframe: ../airframes/default.yaml
    runtime: *frontend
    progress_speed_max: 25
  - name: dense
    label: "LOONG dense (v_theta,max 8)"
    airframe: ../airframes/default.yaml
    runtime: *frontend
    progress_speed_max: 8
rows:
  - {scenario: super, configuration: fmax25, label: "time-critical task: LOONG (f_max 25)",
     paper: {successes: 10, trials: 10, avg_speed: 22.10, avg_peak_speed: 33.15, avg_flight_time: 4.64, compute_ms: 5.87}}
  - {scenario: forest, configuration: high_speed, label: "cluttered forest: LOONG high-speed",
     paper: {successes: 6, trials: 10, avg_speed: 13.63, avg_peak_speed: 20.60, avg_flight_time: 4.56, compute_ms: 6.84}}
  - {scenario: forest, configuration: dense, label: "cluttered forest: LOONG dense",
     paper: {successes: 10, trials: 10, avg_speed: 6.94, avg_peak_speed: 9.28, avg_flight_time: 9.15, compute_ms: 6.43}}
