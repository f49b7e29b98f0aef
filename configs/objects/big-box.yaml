name: big-box
roles: ["query"]
description: "Closed cardboard box."
dimensions: [0.55, 0.35, 0.3]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [180, 140, 90]
  shape: {"box": {"size": [0.55, 0.35, 0.3], "center": [0, 0, 0.15]}}
