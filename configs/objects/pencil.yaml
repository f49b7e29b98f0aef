name: pencil
roles: ["query"]
description: "Pencil lying flat."
dimensions: [0.19, 0.007, 0.007]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  voxel: 0.0003
  color: [230, 180, 30]
  shape: {"union": [{"cylinder": {"radius": 0.0035, "height": 0.175, "center": [-0.0075, 0, 0.0035], "rotate": [0, 90, 0]}}, {"cone": {"radius_bottom": 0.0035, "radius_top": 0.0005, "height": 0.015, "center": [0.0875, 0, 0.0035], "rotate": [0, 90, 0]}}]}
