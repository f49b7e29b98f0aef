name: crackers-box
roles: ["query"]
description: "Cracker box standing upright."
dimensions: [0.16, 0.06, 0.21]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [200, 40, 40]
  shape: {"box": {"size": [0.16, 0.06, 0.21], "center": [0, 0, 0.105]}}
