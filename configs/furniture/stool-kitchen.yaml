name: stool-kitchen
roles: ["furniture"]
description: "Stool (Kitchen), the catalogue's kitchen_stool; unseen by every pair."
dimensions: [0.455, 0.455, 0.984]
licence: CC-BY-3.0
attribution: "Scopia"
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/Scopia.sh3f
  path: scopia/kitchen_stool/kitchen_stool.obj
  up: y
  size: [0.455, 0.455, 0.984]
  licence: CC-BY-3.0
  creator: "Scopia (Stool, Sweet Home 3D catalogue Scopia.sh3f)"
furniture:
  kind: stool
  model: "Scopia#kitchen_stool"
