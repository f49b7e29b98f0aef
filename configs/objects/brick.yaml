name: brick
roles: ["query"]
description: Clay building brick lying flat.
dimensions: [0.215, 0.1025, 0.065]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [170, 70, 50]
  shape: {"box": {"size": [0.215, 0.1025, 0.065], "center": [0, 0, 0.0325]}}
