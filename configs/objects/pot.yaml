name: pot
roles: ["query"]
description: "Cooking pot with two loop handles."
dimensions: [0.27, 0.22, 0.16]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [150, 150, 155]
  shape: {"union": [{"difference": [{"cylinder": {"radius": 0.11, "height": 0.16, "center": [0, 0, 0.08]}}, {"cylinder": {"radius": 0.106, "height": 0.16, "center": [0, 0, 0.085]}}]}, {"intersection": [{"torus": {"major": 0.02, "minor": 0.005, "center": [0.11, 0, 0.14], "rotate": [90, 0, 0]}}, {"box": {"size": [0.05, 0.05, 0.05], "center": [0.135, 0, 0.14]}}]}, {"intersection": [{"torus": {"major": 0.02, "minor": 0.005, "center": [-0.11, 0, 0.14], "rotate": [90, 0, 0]}}, {"box": {"size": [0.05, 0.05, 0.05], "center": [-0.135, 0, 0.14]}}]}]}
