name: headphones
roles: ["query"]
description: "Over-ear headphones standing on their ear cups."
dimensions: [0.205, 0.08, 0.137]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [30, 30, 35]
  shape: {"union": [{"intersection": [{"torus": {"major": 0.085, "minor": 0.012, "center": [0, 0, 0.04], "rotate": [90, 0, 0]}}, {"box": {"size": [0.25, 0.05, 0.1], "center": [0, 0, 0.09]}}]}, {"cylinder": {"radius": 0.04, "height": 0.035, "center": [0.085, 0, 0.04], "rotate": [0, 90, 0]}}, {"cylinder": {"radius": 0.04, "height": 0.035, "center": [-0.085, 0, 0.04], "rotate": [0, 90, 0]}}]}
