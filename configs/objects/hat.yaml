name: hat
roles: ["query"]
description: "Brimmed hat, hollow crown."
dimensions: [0.36, 0.36, 0.128]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [90, 70, 50]
  shape: {"difference": [{"union": [{"cylinder": {"radius": 0.18, "height": 0.008, "center": [0, 0, 0.004]}}, {"cylinder": {"radius": 0.1, "height": 0.128, "center": [0, 0, 0.064]}}]}, {"cylinder": {"radius": 0.096, "height": 0.124, "center": [0, 0, 0.062]}}]}
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/Scopia.sh3f
  path: scopia/chapeau/chapeau.obj
  up: y
  size: [0.3610, 0.4240, 0.1500]
  licence: CC-BY-3.0
  creator: "Scopia (Hat, Sweet Home 3D catalogue Scopia.sh3f)"
