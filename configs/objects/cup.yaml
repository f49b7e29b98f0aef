name: cup
roles: ["query"]
description: "Teacup, a tapered shell with a small handle."
dimensions: [0.11, 0.09, 0.065]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  voxel: 0.0006
  color: [240, 240, 235]
  shape: {"difference": [{"union": [{"cone": {"radius_bottom": 0.03, "radius_top": 0.045, "height": 0.065, "center": [0, 0, 0.0325]}}, {"torus": {"major": 0.017, "minor": 0.004, "center": [0.043, 0, 0.035], "rotate": [90, 0, 0]}}]}, {"cone": {"radius_bottom": 0.027, "radius_top": 0.042, "height": 0.065, "center": [0, 0, 0.0355]}}]}
