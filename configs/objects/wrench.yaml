name: wrench
roles: ["query"]
description: "Open-end wrench lying flat."
dimensions: [0.2, 0.036, 0.006]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  voxel: 0.0005
  color: [160, 160, 170]
  shape: {"union": [{"box": {"size": [0.16, 0.016, 0.006], "center": [0, 0, 0.003]}}, {"difference": [{"cylinder": {"radius": 0.018, "height": 0.006, "center": [0.082, 0, 0.003]}}, {"box": {"size": [0.02, 0.012, 0.01], "center": [0.094, 0, 0.003]}}]}, {"difference": [{"cylinder": {"radius": 0.018, "height": 0.006, "center": [-0.082, 0, 0.003]}}, {"box": {"size": [0.02, 0.012, 0.01], "center": [-0.094, 0, 0.003]}}]}]}
