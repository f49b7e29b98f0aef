name: bowl
roles: ["query"]
description: "Cereal bowl, a spherical shell with a flat foot."
dimensions: [0.16, 0.16, 0.075]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [230, 220, 200]
  shape: {"difference": [{"intersection": [{"sphere": {"radius": 0.08, "center": [0, 0, 0.075]}}, {"box": {"size": [0.2, 0.2, 0.075], "center": [0, 0, 0.0375]}}]}, {"sphere": {"radius": 0.076, "center": [0, 0, 0.081]}}]}
# The catalogue's serving bowl (40.1 x 40.1 x 20.4 cm) scaled uniformly by 0.4 to a cereal bowl.
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/Scopia.sh3f
  path: scopia/bowl/bowl.obj
  up: y
  size: [0.1604, 0.1604, 0.0816]
  licence: CC-BY-3.0
  creator: "Scopia (Bowl, Sweet Home 3D catalogue Scopia.sh3f)"
