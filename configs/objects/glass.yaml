name: glass
roles: ["query"]
description: "Drinking glass (tumbler), open top."
dimensions: [0.07, 0.07, 0.097]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  voxel: 0.0006
  color: [200, 220, 230]
  shape: {"difference": [{"cone": {"radius_bottom": 0.03, "radius_top": 0.035, "height": 0.097, "center": [0, 0, 0.0485]}}, {"cone": {"radius_bottom": 0.0275, "radius_top": 0.0325, "height": 0.097, "center": [0, 0, 0.0525]}}]}
