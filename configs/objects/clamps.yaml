name: clamps
roles: ["query"]
description: "C-clamp standing on its back."
dimensions: [0.09, 0.015, 0.12]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  voxel: 0.0006
  color: [200, 60, 30]
  shape: {"union": [{"box": {"size": [0.02, 0.015, 0.12], "center": [0, 0, 0.06]}}, {"box": {"size": [0.08, 0.015, 0.02], "center": [0.04, 0, 0.11]}}, {"box": {"size": [0.08, 0.015, 0.02], "center": [0.04, 0, 0.01]}}, {"cylinder": {"radius": 0.005, "height": 0.1, "center": [0.07, 0, 0.07]}}]}
