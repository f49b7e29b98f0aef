name: padlock
roles: ["query"]
description: "Padlock with its shackle."
dimensions: [0.05, 0.025, 0.067]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  voxel: 0.0004
  color: [200, 170, 60]
  shape: {"union": [{"box": {"size": [0.05, 0.025, 0.045], "center": [0, 0, 0.0225], "round": 0.004}}, {"intersection": [{"torus": {"major": 0.018, "minor": 0.004, "center": [0, 0, 0.045], "rotate": [90, 0, 0]}}, {"box": {"size": [0.05, 0.02, 0.03], "center": [0, 0, 0.06]}}]}]}
