name: scissors
roles: ["query"]
description: "Scissors lying flat (closed)."
dimensions: [0.132, 0.056, 0.006]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  voxel: 0.0004
  color: [60, 60, 70]
  shape: {"union": [{"box": {"size": [0.1, 0.008, 0.003], "center": [0.045, 0.002, 0.0015], "rotate": [0, 0, 3]}}, {"box": {"size": [0.1, 0.008, 0.003], "center": [0.045, -0.002, 0.0045], "rotate": [0, 0, -3]}}, {"torus": {"major": 0.012, "minor": 0.003, "center": [-0.022, 0.013, 0.003]}}, {"torus": {"major": 0.012, "minor": 0.003, "center": [-0.022, -0.013, 0.003]}}]}
