name: hanging-rack
roles: ["scene"]
description: "Clothes rack: two posts on feet and a top bar."
dimensions: [1.12, 0.358, 1.25]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [60, 60, 65]
  shape: {"union": [{"cylinder": {"radius": 0.015, "height": 1.22, "center": [0.545, 0, 0.63]}}, {"cylinder": {"radius": 0.015, "height": 1.22, "center": [-0.545, 0, 0.63]}}, {"cylinder": {"radius": 0.015, "height": 1.12, "center": [0, 0, 1.235], "rotate": [0, 90, 0]}}, {"box": {"size": [0.05, 0.358, 0.03], "center": [0.545, 0, 0.015]}}, {"box": {"size": [0.05, 0.358, 0.03], "center": [-0.545, 0, 0.015]}}]}
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/Scopia.sh3f
  path: scopia/clothes-rack/clothes-rack.obj
  up: y
  size: [1.1190, 0.3580, 1.2510]
  licence: CC-BY-3.0
  creator: "Scopia (Clothes rack, Sweet Home 3D catalogue Scopia.sh3f)"
