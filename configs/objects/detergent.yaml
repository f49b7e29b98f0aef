name: detergent
roles: ["query"]
description: "Detergent bottle with a cap."
dimensions: [0.11, 0.053, 0.201]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [60, 140, 220]
  shape: {"union": [{"box": {"size": [0.11, 0.053, 0.17], "center": [0, 0, 0.085], "round": 0.01}}, {"cylinder": {"radius": 0.02, "height": 0.031, "center": [0, 0, 0.1855]}}]}
