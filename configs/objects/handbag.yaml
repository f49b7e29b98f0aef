name: handbag
roles: ["query"]
description: "Handbag with a loop handle."
dimensions: [0.26, 0.12, 0.268]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [120, 40, 30]
  shape: {"union": [{"box": {"size": [0.26, 0.12, 0.19], "center": [0, 0, 0.095], "round": 0.02}}, {"intersection": [{"torus": {"major": 0.07, "minor": 0.008, "center": [0, 0, 0.19], "rotate": [90, 0, 0]}}, {"box": {"size": [0.2, 0.05, 0.1], "center": [0, 0, 0.24]}}]}]}
