name: frying-pan
roles: ["query"]
description: "Frying pan with a long handle."
dimensions: [0.462, 0.26, 0.06]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [50, 50, 55]
  shape: {"union": [{"difference": [{"cylinder": {"radius": 0.13, "height": 0.045, "center": [0, 0, 0.0225]}}, {"cylinder": {"radius": 0.126, "height": 0.045, "center": [0, 0, 0.0265]}}]}, {"capsule": {"a": [0.125, 0, 0.035], "b": [0.32, 0, 0.048], "radius": 0.012}}]}
