name: tool-box
roles: ["query"]
description: "Tool box with a carrying handle."
dimensions: [0.45, 0.2, 0.25]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [200, 30, 30]
  shape: {"union": [{"box": {"size": [0.45, 0.2, 0.18], "center": [0, 0, 0.09], "round": 0.01}}, {"cylinder": {"radius": 0.012, "height": 0.2, "center": [0, 0, 0.238], "rotate": [0, 90, 0]}}, {"box": {"size": [0.02, 0.02, 0.07], "center": [0.09, 0, 0.215]}}, {"box": {"size": [0.02, 0.02, 0.07], "center": [-0.09, 0, 0.215]}}]}
