name: orange
roles: ["query"]
description: "Orange."
dimensions: [0.08, 0.08, 0.08]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [240, 140, 20]
  shape: {"sphere": {"radius": 0.04, "center": [0, 0, 0.04]}}
