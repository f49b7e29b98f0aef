name: bleach
roles: ["query"]
description: "Bleach bottle with a narrow neck and cap."
dimensions: [0.096, 0.07, 0.3]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [240, 240, 250]
  shape: {"union": [{"box": {"size": [0.096, 0.07, 0.22], "center": [0, 0, 0.11], "round": 0.012}}, {"cylinder": {"radius": 0.016, "height": 0.05, "center": [0, 0, 0.245]}}, {"cylinder": {"radius": 0.019, "height": 0.03, "center": [0, 0, 0.285]}}]}
