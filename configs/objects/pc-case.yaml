name: pc-case
roles: ["query"]
description: "Tower computer case."
dimensions: [0.2, 0.45, 0.43]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [30, 30, 30]
  shape: {"box": {"size": [0.2, 0.45, 0.43], "center": [0, 0, 0.215], "round": 0.005}}
