name: football
roles: ["query"]
description: "Football (soccer ball)."
dimensions: [0.22, 0.22, 0.22]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [240, 240, 240]
  shape: {"sphere": {"radius": 0.11, "center": [0, 0, 0.11]}}
