name: saucepan
roles: ["query"]
description: "Saucepan with a long handle."
dimensions: [0.36, 0.18, 0.1]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [180, 180, 185]
  shape: {"union": [{"difference": [{"cylinder": {"radius": 0.09, "height": 0.1, "center": [0, 0, 0.05]}}, {"cylinder": {"radius": 0.086, "height": 0.1, "center": [0, 0, 0.054]}}]}, {"capsule": {"a": [0.09, 0, 0.085], "b": [0.26, 0, 0.09], "radius": 0.01}}]}
