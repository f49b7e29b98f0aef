name: sink-with-tap
roles: ["scene"]
description: "Sink cabinet with a 20 cm deep basin and a tall tap whose outlet (5 cm across, its underside at 1.12 m) points down over the basin centre."
dimensions: [0.6, 0.6, 1.177]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [220, 220, 225]
  shape: {"union": [{"difference": [{"box": {"size": [0.6, 0.6, 0.85], "center": [0, 0, 0.425]}}, {"box": {"size": [0.45, 0.36, 0.4], "center": [0, 0.03, 0.85]}}]}, {"cylinder": {"radius": 0.02, "height": 0.32, "center": [0, -0.25, 1.01]}}, {"capsule": {"a": [0, -0.25, 1.16], "b": [0, 0.03, 1.16], "radius": 0.018}}, {"cylinder": {"radius": 0.025, "height": 0.05, "center": [0, 0.03, 1.145]}}]}
# No `real:` model: the catalogue's sink cabinet (Sweet Home 3D, BlendSwap-CC-0, "Sink cabinet") has
# its basin floor at 0.667 m and its outlet near 1.0 m, too little room for the Fill pairs' buckets,
# pots and pitchers, which this procedural sink's tall tap leaves.
