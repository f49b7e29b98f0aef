name: nail
roles: ["query"]
description: "Nail lying flat."
dimensions: [0.0615, 0.008, 0.008]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  voxel: 0.00025
  color: [150, 150, 150]
  shape: {"union": [{"cylinder": {"radius": 0.0015, "height": 0.06, "center": [0, 0, 0.004], "rotate": [0, 90, 0]}}, {"cylinder": {"radius": 0.004, "height": 0.0015, "center": [-0.03, 0, 0.004], "rotate": [0, 90, 0]}}]}
