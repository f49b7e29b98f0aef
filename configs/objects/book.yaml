name: book
roles: ["query"]
description: "Closed hardback book lying flat."
dimensions: [0.281, 0.184, 0.024]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [120, 30, 40]
  shape: {"box": {"size": [0.281, 0.184, 0.024], "center": [0, 0, 0.012]}}
