name: pear
roles: ["query"]
description: "Pear with a stem."
dimensions: [0.07, 0.07, 0.12]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [170, 190, 60]
  shape: {"union": [{"sphere": {"radius": 0.035, "center": [0, 0, 0.035]}}, {"ellipsoid": {"radii": [0.023, 0.023, 0.035], "center": [0, 0, 0.075]}}, {"capsule": {"a": [0, 0, 0.105], "b": [0, 0, 0.117], "radius": 0.003}}]}
