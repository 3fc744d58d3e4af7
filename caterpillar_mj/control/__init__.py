"""Controllers: low level (impedance law, legs, grip) and high level (CPG, ganglia)."""
