name: bucket
roles: ["query"]
description: "Plastic bucket, tapered, with a bail handle."
dimensions: [0.308, 0.3, 0.434]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [40, 90, 170]
  shape: {"union": [{"difference": [{"cone": {"radius_bottom": 0.13, "radius_top": 0.15, "height": 0.28, "center": [0, 0, 0.14]}}, {"cone": {"radius_bottom": 0.125, "radius_top": 0.145, "height": 0.28, "center": [0, 0, 0.145]}}]}, {"intersection": [{"torus": {"major": 0.15, "minor": 0.004, "center": [0, 0, 0.28], "rotate": [90, 0, 0]}}, {"box": {"size": [0.4, 0.1, 0.16], "center": [0, 0, 0.36]}}]}]}
