name: apple
roles: ["query"]
description: "Apple with a stem."
dimensions: [0.08, 0.08, 0.084]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [190, 30, 30]
  shape: {"union": [{"ellipsoid": {"radii": [0.04, 0.04, 0.037], "center": [0, 0, 0.037]}}, {"capsule": {"a": [0, 0, 0.07], "b": [0, 0, 0.081], "radius": 0.003}}]}
