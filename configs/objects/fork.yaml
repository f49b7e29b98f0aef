name: fork
roles: ["query"]
description: "Table fork lying flat."
dimensions: [0.02, 0.175, 0.004]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  voxel: 0.0004
  color: [200, 200, 205]
  shape: {"union": [{"box": {"size": [0.012, 0.11, 0.004], "center": [0, -0.05, 0.002]}}, {"box": {"size": [0.02, 0.02, 0.004], "center": [0, 0.015, 0.002]}}, {"box": {"size": [0.003, 0.045, 0.003], "center": [-0.0085, 0.0475, 0.0015]}}, {"box": {"size": [0.003, 0.045, 0.003], "center": [-0.003, 0.0475, 0.0015]}}, {"box": {"size": [0.003, 0.045, 0.003], "center": [0.003, 0.0475, 0.0015]}}, {"box": {"size": [0.003, 0.045, 0.003], "center": [0.0085, 0.0475, 0.0015]}}]}
