name: wine-bottle
roles: ["query"]
description: "Wine bottle."
dimensions: [0.078, 0.078, 0.3]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [30, 70, 40]
  shape: {"union": [{"cylinder": {"radius": 0.039, "height": 0.2, "center": [0, 0, 0.1]}}, {"cone": {"radius_bottom": 0.039, "radius_top": 0.0125, "height": 0.05, "center": [0, 0, 0.225]}}, {"cylinder": {"radius": 0.0125, "height": 0.05, "center": [0, 0, 0.275]}}]}
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/Scopia.sh3f
  path: scopia/wine_bottle/wine_bottle.obj
  up: y
  size: [0.0780, 0.0780, 0.3000]
  licence: CC-BY-3.0
  creator: "Scopia (Wine bottle, Sweet Home 3D catalogue Scopia.sh3f)"
