name: lemon
roles: ["query"]
description: "Lemon lying on its side."
dimensions: [0.08, 0.06, 0.06]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [240, 220, 40]
  shape: {"ellipsoid": {"radii": [0.04, 0.03, 0.03], "center": [0, 0, 0.03]}}
