name: orange
roles: ["query"]
description: "Orange."
dimensions: [0.08, 0.08, 0.08]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [240, 140, 20]
  shape: {"sphere": {"radius": 0.04, "center": [0, 0, 0.04]}}
# The second orange of the catalogue's fruit bowl, each fruit being its own material.
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/Scopia.sh3f
  path: scopia/bowlWithFruits/bowlWithFruits.obj
  materials: [orange2]
  up: y
  size: [0.0826, 0.0833, 0.0842]
  licence: CC-BY-3.0
  creator: "Scopia (Bowl with fruits, Sweet Home 3D catalogue Scopia.sh3f)"
