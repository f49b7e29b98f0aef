name: pc-mouse
roles: ["query"]
description: "Computer mouse."
dimensions: [0.062, 0.11, 0.035]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  voxel: 0.0005
  color: [50, 50, 55]
  shape: {"intersection": [{"ellipsoid": {"radii": [0.031, 0.055, 0.035], "center": [0, 0, 0]}}, {"box": {"size": [0.1, 0.2, 0.05], "center": [0, 0, 0.025]}}]}
