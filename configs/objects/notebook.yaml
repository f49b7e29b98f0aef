name: notebook
roles: ["query"]
description: "A5 notebook lying flat."
dimensions: [0.148, 0.21, 0.012]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [40, 80, 160]
  shape: {"box": {"size": [0.148, 0.21, 0.012], "center": [0, 0, 0.006]}}
