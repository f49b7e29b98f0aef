name: coffee-can
roles: ["query"]
description: "Closed coffee can."
dimensions: [0.1, 0.1, 0.14]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [40, 60, 120]
  shape: {"cylinder": {"radius": 0.05, "height": 0.14, "center": [0, 0, 0.07]}}
