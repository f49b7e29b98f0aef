name: bowl
roles: ["query"]
description: "Cereal bowl, a spherical shell with a flat foot."
dimensions: [0.16, 0.16, 0.075]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [230, 220, 200]
  shape: {"difference": [{"intersection": [{"sphere": {"radius": 0.08, "center": [0, 0, 0.075]}}, {"box": {"size": [0.2, 0.2, 0.075], "center": [0, 0, 0.0375]}}]}, {"sphere": {"radius": 0.076, "center": [0, 0, 0.081]}}]}
