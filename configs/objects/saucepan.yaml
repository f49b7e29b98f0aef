name: saucepan
roles: ["query"]
description: "Saucepan with a long handle ending in a hanging ring."
dimensions: [0.394, 0.18, 0.121]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [180, 180, 185]
  shape: {"union": [{"difference": [{"cylinder": {"radius": 0.09, "height": 0.1, "center": [0, 0, 0.05]}}, {"cylinder": {"radius": 0.086, "height": 0.1, "center": [0, 0, 0.054]}}]}, {"capsule": {"a": [0.09, 0, 0.085], "b": [0.24, 0, 0.09], "radius": 0.01}}, {"torus": {"major": 0.025, "minor": 0.006, "center": [0.27, 0, 0.09], "rotate": [90, 0, 0]}}]}
