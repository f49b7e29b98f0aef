name: printer
roles: ["query"]
description: "Inkjet printer."
dimensions: [0.446, 0.332, 0.189]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [60, 60, 65]
  shape: {"box": {"size": [0.446, 0.332, 0.189], "center": [0, 0, 0.0945], "round": 0.01}}
