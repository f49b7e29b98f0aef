name: shelf-kids
roles: ["furniture"]
description: "Shelves (Bedroom), the catalogue's kids_shelves; unseen by every pair."
dimensions: [1.01, 0.424, 1.907]
licence: CC-BY-3.0
attribution: "Scopia"
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/Scopia.sh3f
  path: scopia/kids_shelves/kids_shelves.obj
  up: y
  size: [1.01, 0.424, 1.907]
  licence: CC-BY-3.0
  creator: "Scopia (Shelves, Sweet Home 3D catalogue Scopia.sh3f)"
furniture:
  kind: shelf
  model: "Scopia#kids_shelves"
  against_wall: true
