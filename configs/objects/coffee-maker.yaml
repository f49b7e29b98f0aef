name: coffee-maker
roles: ["query"]
description: "Drip coffee maker with its carafe."
dimensions: [0.2, 0.25, 0.3]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [30, 30, 35]
  shape: {"union": [{"box": {"size": [0.2, 0.25, 0.04], "center": [0, 0, 0.02]}}, {"box": {"size": [0.2, 0.09, 0.3], "center": [0, -0.08, 0.15]}}, {"box": {"size": [0.2, 0.25, 0.06], "center": [0, 0, 0.27]}}, {"cylinder": {"radius": 0.06, "height": 0.14, "center": [0, 0.04, 0.11]}}]}
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/KatorLegaz.sh3f
  path: katorlegaz/coffee-maker/coffee-maker.obj
  up: y
  size: [0.1860, 0.2870, 0.3000]
  licence: CC-BY-3.0
  creator: "Kator Legaz (Coffee maker, Sweet Home 3D catalogue KatorLegaz.sh3f)"
