name: chair
roles: ["query"]
description: "Dining chair with a backrest."
dimensions: [0.45, 0.45, 0.87]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [140, 90, 50]
  shape: {"union": [{"box": {"size": [0.45, 0.45, 0.04], "center": [0, 0, 0.45]}}, {"box": {"size": [0.04, 0.04, 0.43], "center": [-0.2, -0.2, 0.215]}}, {"box": {"size": [0.04, 0.04, 0.43], "center": [-0.2, 0.2, 0.215]}}, {"box": {"size": [0.04, 0.04, 0.43], "center": [0.2, -0.2, 0.215]}}, {"box": {"size": [0.04, 0.04, 0.43], "center": [0.2, 0.2, 0.215]}}, {"box": {"size": [0.45, 0.04, 0.4], "center": [0, -0.205, 0.67]}}]}
