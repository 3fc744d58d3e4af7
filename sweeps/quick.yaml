# A small sweep for tests, CI and the throughput benchmark: 4 runs of 6 s, i.e. 1 s past
# the default 5 s of settling, so the metrics are rough; what it checks is the machinery
# (table, resumability, backends) and the parallel speed-up.
#   caterpillar-mj sweep sweeps/quick.yaml --out out/quick --workers 2
description: quick check of the sweep machinery
duration_s: 6
seeds: [0]
terrains:
  - flat
  - incline:angle_deg=30
  - vertical
  - upside_down
