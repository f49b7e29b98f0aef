name: bed-captains
roles: ["furniture"]
description: "Captain's bed (Bedroom), the catalogue's captains-bed; unseen by every pair."
dimensions: [0.982, 2.092, 0.866]
licence: CC-BY-3.0
attribution: "Scopia"
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/Scopia.sh3f
  path: scopia/captains-bed/captains-bed.obj
  up: y
  size: [0.982, 2.092, 0.866]
  licence: CC-BY-3.0
  creator: "Scopia (Captain's bed, Sweet Home 3D catalogue Scopia.sh3f)"
furniture:
  kind: bed
  model: "Scopia#captains-bed"
  against_wall: true
