# A small campaign for looking at the overlay pictures (docs/notes/2026-12-22-campaign-pictures.md):
# 3 trials each of the SUPER map at f_max 25 (table3.yaml's first row), the forest rule of
# table3.yaml at v_theta,max 25 (a world per trial) and one fixed forest crossed from three
# perturbed starts (one world: every trunk drawn). About 2-3 minutes on one worker.
#   loong campaign run campaigns/pictures.yaml --out out/pictures --workers 1
#   for f in out/pictures/top_*.svg; do rsvg-convert -w 900 -b white $f -o ${f%.svg}.png; done
campaign: pictures
title: "Overlay pictures check (3 trials per row)"
scenarios:
  - name: super
    label: "time-critical task (SUPER map)"
    world: "map:../../shared/data/maps/super_random_map_24_6635.pcd"
    start: [0, -50, 1.5]
    goal: [0, 50, 1.5]
    trials: 3
    seed: 1
    time_limit: 20
  - name: forest
    label: "cluttered forest 60 x 60 m"
    world: "forest:seed={trial_seed},size=60x60,height=4.5-5"
    start_goal: {rule: opposite_sides, centre: [0, 0], radius: 32, height: 1.5}
    trials: 3
    seed: 1
    time_limit: 30
  - name: forest1
    label: "one forest, three starts"
    world: "forest:seed=1,size=60x60,height=4.5-5"
    start: [-32, 0, 1.5]
    goal: [32, 0, 1.5]
    trials: 3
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
rows:
  - {scenario: super, configuration: fmax25, label: "time-critical task: LOONG (f_max 25)"}
  - {scenario: forest, configuration: high_speed, label: "cluttered forest: LOONG high-speed"}
  - {scenario: forest1, configuration: high_speed, label: "one forest: LOONG high-speed"}
