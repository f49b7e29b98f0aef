name: tape
roles: ["query"]
description: "Roll of tape lying flat."
dimensions: [0.11, 0.11, 0.048]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [200, 190, 150]
  shape: {"difference": [{"cylinder": {"radius": 0.055, "height": 0.048, "center": [0, 0, 0.024]}}, {"cylinder": {"radius": 0.038, "height": 0.048, "center": [0, 0, 0.024]}}]}
