name: toaster
roles: ["query"]
description: "Two-slot toaster."
dimensions: [0.27, 0.155, 0.174]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [200, 200, 205]
  shape: {"difference": [{"box": {"size": [0.27, 0.155, 0.174], "center": [0, 0, 0.087], "round": 0.015}}, {"box": {"size": [0.15, 0.03, 0.12], "center": [0, -0.03, 0.15]}}, {"box": {"size": [0.15, 0.03, 0.12], "center": [0, 0.03, 0.15]}}]}
