name: pudding-box
roles: ["query"]
description: "Pudding mix box standing upright."
dimensions: [0.089, 0.035, 0.11]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [150, 90, 40]
  shape: {"box": {"size": [0.089, 0.035, 0.11], "center": [0, 0, 0.055]}}
