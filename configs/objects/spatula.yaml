name: spatula
roles: ["query"]
description: "Kitchen spatula lying flat."
dimensions: [0.079, 0.464, 0.015]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [30, 30, 30]
  shape: {"union": [{"box": {"size": [0.025, 0.3, 0.015], "center": [0, -0.082, 0.0075]}}, {"box": {"size": [0.079, 0.164, 0.004], "center": [0, 0.15, 0.002]}}]}
