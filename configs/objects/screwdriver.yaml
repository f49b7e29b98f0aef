name: screwdriver
roles: ["query"]
description: "Screwdriver lying flat."
dimensions: [0.255, 0.0306, 0.0306]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  voxel: 0.0005
  color: [200, 30, 30]
  shape: {"union": [{"cylinder": {"radius": 0.0153, "height": 0.1, "center": [-0.0775, 0, 0.0153], "rotate": [0, 90, 0]}}, {"cylinder": {"radius": 0.003, "height": 0.155, "center": [0.05, 0, 0.0153], "rotate": [0, 90, 0]}}]}
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/Scopia.sh3f
  path: scopia/tournevis/tournevis.obj
  up: y
  size: [0.2550, 0.0306, 0.0306]
  licence: CC-BY-3.0
  creator: "Scopia (Screwdriver, Sweet Home 3D catalogue Scopia.sh3f)"
