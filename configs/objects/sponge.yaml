name: sponge
roles: ["query"]
description: "Kitchen sponge."
dimensions: [0.095, 0.065, 0.03]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [240, 210, 60]
  shape: {"box": {"size": [0.095, 0.065, 0.03], "center": [0, 0, 0.015], "round": 0.004}}
