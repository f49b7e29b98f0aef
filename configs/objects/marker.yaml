name: marker
roles: ["query"]
description: "Text marker lying flat."
dimensions: [0.12, 0.017, 0.017]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  voxel: 0.0005
  color: [240, 240, 60]
  shape: {"cylinder": {"radius": 0.0085, "height": 0.12, "center": [0, 0, 0.0085], "rotate": [0, 90, 0]}}
