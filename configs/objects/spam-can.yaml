name: spam-can
roles: ["query"]
description: "Rectangular meat can with rounded edges."
dimensions: [0.1, 0.06, 0.083]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [40, 60, 160]
  shape: {"box": {"size": [0.1, 0.06, 0.083], "center": [0, 0, 0.0415], "round": 0.008}}
