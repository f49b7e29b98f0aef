name: chair-white-kitchen
roles: ["furniture"]
description: "Chair (Living room), the catalogue's white_kitchen_chair; unseen by every pair."
dimensions: [0.427, 0.469, 0.86]
licence: CC-BY-3.0
attribution: "Scopia"
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/Scopia.sh3f
  path: scopia/white_kitchen_chair/white_kitchen_chair.obj
  up: y
  size: [0.427, 0.469, 0.86]
  licence: CC-BY-3.0
  creator: "Scopia (Chair, Sweet Home 3D catalogue Scopia.sh3f)"
furniture:
  kind: chair
  model: "Scopia#white_kitchen_chair"
