# Hard ground with per-run randomized parameters (sim.randomize: friction, bar mass, strut
# force, cable stiffness and the initial pose drawn from each seed), 40 s each; the rough
# profile is drawn from the seed too. results.csv has one row per run; spread.csv and the
# CLI print the velocity mean and standard deviation per terrain (docs/terrains.md).
#   caterpillar-mj sweep sweeps/hard_terrain.yaml --out out/hard_terrain --workers 2
description: hard ground, sim.randomize on, seeds 0-9, 40 s
duration_s: 40
seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
terrains:
  - flat
  - vertical:radius_m=0.002
  - incline:angle_deg=60,radius_m=0.002
  - ledge:height_m=0.03
  - step:height_m=0.002
  - step:height_m=-0.002
  - gap:width_m=0.013
  - rough:rms_m=0.0003
overrides:
  sim.randomize.enabled: true
