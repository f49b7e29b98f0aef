name: pc-monitor
roles: ["query"]
description: "Flat monitor on a stand."
dimensions: [0.5, 0.18, 0.44]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [20, 20, 25]
  shape: {"union": [{"box": {"size": [0.5, 0.03, 0.32], "center": [0, 0, 0.28]}}, {"box": {"size": [0.04, 0.03, 0.13], "center": [0, 0, 0.075]}}, {"box": {"size": [0.2, 0.18, 0.015], "center": [0, 0, 0.0075]}}]}
