name: umbrella
roles: ["query"]
description: "Folded umbrella with a J-shaped handle, standing."
dimensions: [0.128, 0.07, 0.902]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [30, 30, 60]
  shape: {"union": [{"cylinder": {"radius": 0.006, "height": 0.8, "center": [0, 0, 0.4]}}, {"cone": {"radius_bottom": 0.012, "radius_top": 0.035, "height": 0.45, "center": [0, 0, 0.305]}}, {"cylinder": {"radius": 0.012, "height": 0.05, "center": [0, 0, 0.825]}}, {"intersection": [{"torus": {"major": 0.04, "minor": 0.012, "center": [0.04, 0, 0.85], "rotate": [90, 0, 0]}}, {"box": {"size": [0.2, 0.05, 0.06], "center": [0.04, 0, 0.88]}}]}, {"capsule": {"a": [0.08, 0, 0.85], "b": [0.08, 0, 0.83], "radius": 0.012}}]}
