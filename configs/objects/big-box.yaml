name: big-box
roles: ["query"]
description: "Closed cardboard box."
dimensions: [0.55, 0.35, 0.3]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [180, 140, 90]
  shape: {"box": {"size": [0.55, 0.35, 0.3], "center": [0, 0, 0.15]}}
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/Scopia.sh3f
  path: scopia/cardboard-box/cardboard-box.obj
  up: y
  size: [0.5500, 0.3500, 0.3000]
  licence: CC-BY-3.0
  creator: "Scopia (Cardboard box, Sweet Home 3D catalogue Scopia.sh3f)"
