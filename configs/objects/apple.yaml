name: apple
roles: ["query"]
description: "Apple with a stem."
dimensions: [0.08, 0.08, 0.084]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [190, 30, 30]
  shape: {"union": [{"ellipsoid": {"radii": [0.04, 0.04, 0.037], "center": [0, 0, 0.037]}}, {"capsule": {"a": [0, 0, 0.07], "b": [0, 0, 0.081], "radius": 0.003}}]}
# The second apple (and its stem) of the catalogue's fruit bowl, each fruit being its own material.
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/Scopia.sh3f
  path: scopia/bowlWithFruits/bowlWithFruits.obj
  materials: [apple2, applePal2]
  up: y
  size: [0.0767, 0.0777, 0.0803]
  licence: CC-BY-3.0
  creator: "Scopia (Bowl with fruits, Sweet Home 3D catalogue Scopia.sh3f)"
