name: laptop
roles: ["query"]
description: "Open laptop."
dimensions: [0.339, 0.253, 0.266]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [160, 160, 165]
  shape: {"union": [{"box": {"size": [0.339, 0.253, 0.02], "center": [0, 0, 0.01]}}, {"box": {"size": [0.339, 0.01, 0.246], "center": [0, -0.1215, 0.143]}}]}
