name: hat
roles: ["query"]
description: "Brimmed hat, hollow crown."
dimensions: [0.36, 0.36, 0.128]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [90, 70, 50]
  shape: {"difference": [{"union": [{"cylinder": {"radius": 0.18, "height": 0.008, "center": [0, 0, 0.004]}}, {"cylinder": {"radius": 0.1, "height": 0.128, "center": [0, 0, 0.064]}}]}, {"cylinder": {"radius": 0.096, "height": 0.124, "center": [0, 0, 0.062]}}]}
