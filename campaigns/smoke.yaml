# Four short flights (empty world, 6 m, straight reference, no LiDAR: about a second each): the
# campaign the ctest and cluster/slurm_one_node.sh distribute in different ways.
campaign: smoke
title: "Four short flights (campaign smoke test)"
scenarios:
  - name: line
    label: "empty 6 m"
    world: empty
    start: [0, 0, 1.5]
    goal: [0, 6, 1.5]
    trials: 2
    seed: 3
    time_limit: 6
configurations:
  - name: wide
    runtime:
      sensor: {lidar: off}
      controller: {reference: straight}
  - name: tight
    label: "arrival below 0.3 m/s"
    runtime:
      sensor: {lidar: off}
      trial: {goal_speed: 0.3}
