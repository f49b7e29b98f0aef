name: spoon
roles: ["query"]
description: "Table spoon lying flat."
dimensions: [0.032, 0.18, 0.008]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  voxel: 0.0004
  color: [200, 200, 205]
  shape: {"union": [{"box": {"size": [0.012, 0.13, 0.004], "center": [0, -0.025, 0.002]}}, {"intersection": [{"ellipsoid": {"radii": [0.016, 0.025, 0.008], "center": [0, 0.065, 0.008]}}, {"box": {"size": [0.04, 0.06, 0.008], "center": [0, 0.065, 0.004]}}]}]}
