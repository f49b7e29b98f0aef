name: casserole
roles: ["query"]
description: "Casserole pot with two side handles."
dimensions: [0.3, 0.24, 0.1]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [160, 40, 30]
  shape: {"union": [{"difference": [{"cylinder": {"radius": 0.12, "height": 0.1, "center": [0, 0, 0.05]}}, {"cylinder": {"radius": 0.116, "height": 0.1, "center": [0, 0, 0.054]}}]}, {"box": {"size": [0.04, 0.05, 0.012], "center": [0.13, 0, 0.088]}}, {"box": {"size": [0.04, 0.05, 0.012], "center": [-0.13, 0, 0.088]}}]}
