name: tea-pot
roles: ["query"]
description: "Teapot: round body, lid knob, spout and handle."
dimensions: [0.259, 0.16, 0.164]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [200, 220, 210]
  shape: {"union": [{"intersection": [{"ellipsoid": {"radii": [0.08, 0.08, 0.075], "center": [0, 0, 0.07]}}, {"box": {"size": [0.2, 0.2, 0.14], "center": [0, 0, 0.07]}}]}, {"sphere": {"radius": 0.012, "center": [0, 0, 0.152]}}, {"capsule": {"a": [0.06, 0, 0.05], "b": [0.12, 0, 0.11], "radius": 0.012}}, {"torus": {"major": 0.04, "minor": 0.007, "center": [-0.08, 0, 0.075], "rotate": [90, 0, 0]}}]}
