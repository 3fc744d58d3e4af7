# The terrains of the thesis (Orki 2012, discussion: "sharp incline, curved terrain, upside
# down and vertical climbing" with unchanged control), 40 s each with the default config.
#   caterpillar-mj sweep sweeps/terrains.yaml --out out/terrains --workers 2
description: thesis terrains, default config, 40 s
duration_s: 40
seeds: [0]
terrains:
  - flat
  - incline:angle_deg=30
  - incline:angle_deg=60
  - vertical
  - curved
  - upside_down
