name: wood-table
roles: ["scene"]
description: "Wooden table: top and four legs."
dimensions: [1.6, 0.9, 0.74]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [150, 100, 60]
  shape: {"union": [{"box": {"size": [1.6, 0.9, 0.04], "center": [0, 0, 0.72]}}, {"box": {"size": [0.07, 0.07, 0.7], "center": [-0.74, -0.39, 0.35]}}, {"box": {"size": [0.07, 0.07, 0.7], "center": [-0.74, 0.39, 0.35]}}, {"box": {"size": [0.07, 0.07, 0.7], "center": [0.74, -0.39, 0.35]}}, {"box": {"size": [0.07, 0.07, 0.7], "center": [0.74, 0.39, 0.35]}}]}
