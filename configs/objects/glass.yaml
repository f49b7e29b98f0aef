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
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/KatorLegaz.sh3f
  path: katorlegaz/12-oz-glass/12-oz-glass.obj
  up: y
  size: [0.0700, 0.0700, 0.0970]
  licence: CC-BY-3.0
  creator: "Kator Legaz (Glass, Sweet Home 3D catalogue KatorLegaz.sh3f)"
