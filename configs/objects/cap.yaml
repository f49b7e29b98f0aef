name: cap
roles: ["query"]
description: "Baseball cap, hollow crown and a brim."
dimensions: [0.19, 0.275, 0.09]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [30, 60, 150]
  shape: {"union": [{"difference": [{"intersection": [{"ellipsoid": {"radii": [0.095, 0.1, 0.09], "center": [0, 0, 0]}}, {"box": {"size": [0.3, 0.3, 0.1], "center": [0, 0, 0.05]}}]}, {"ellipsoid": {"radii": [0.091, 0.096, 0.086], "center": [0, 0, 0]}}]}, {"box": {"size": [0.16, 0.09, 0.006], "center": [0, 0.13, 0.003], "round": 0.0029}}]}
