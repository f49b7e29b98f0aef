name: plate
roles: ["query"]
description: "Dinner plate with a shallow well."
dimensions: [0.2, 0.2, 0.022]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  voxel: 0.0007
  color: [245, 245, 240]
  shape: {"difference": [{"cylinder": {"radius": 0.1, "height": 0.022, "center": [0, 0, 0.011]}}, {"cylinder": {"radius": 0.085, "height": 0.022, "center": [0, 0, 0.0265]}}]}
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/KatorLegaz.sh3f
  path: katorlegaz/bread-plate/bread-plate.obj
  up: y
  size: [0.2000, 0.2000, 0.0220]
  licence: CC-BY-3.0
  creator: "Kator Legaz (Plate, Sweet Home 3D catalogue KatorLegaz.sh3f)"
