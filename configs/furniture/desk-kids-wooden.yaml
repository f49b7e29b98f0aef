name: desk-kids-wooden
roles: ["furniture"]
description: "Wooden desk (Office), the catalogue's kids_wooden_desk; unseen by every pair."
dimensions: [1.004, 0.618, 0.746]
licence: CC-BY-3.0
attribution: "Scopia"
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/Scopia.sh3f
  path: scopia/kids_wooden_desk/kids_wooden_desk.obj
  up: y
  size: [1.004, 0.618, 0.746]
  licence: CC-BY-3.0
  creator: "Scopia (Wooden desk, Sweet Home 3D catalogue Scopia.sh3f)"
furniture:
  kind: desk
  model: "Scopia#kids_wooden_desk"
  against_wall: true
