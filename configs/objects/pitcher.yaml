name: pitcher
roles: ["query"]
description: "Water jug with a handle, open top."
dimensions: [0.216, 0.16, 0.22]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [220, 200, 160]
  shape: {"difference": [{"union": [{"cylinder": {"radius": 0.08, "height": 0.22, "center": [0, 0, 0.11]}}, {"torus": {"major": 0.05, "minor": 0.009, "center": [0.08, 0, 0.12], "rotate": [90, 0, 0]}}]}, {"cylinder": {"radius": 0.076, "height": 0.22, "center": [0, 0, 0.115]}}]}
# No real model: the catalogue's jug (Scopia old_jar) has its handle on a diagonal, where the
# Hang-pitcher pose's anchor (the middle of the procedural handle's loop) lies inside the real body.
