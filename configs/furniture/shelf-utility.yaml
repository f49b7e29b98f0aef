name: shelf-utility
roles: ["furniture"]
description: "Shelves (Living room), the catalogue's utility-shelving; unseen by every pair."
dimensions: [0.6, 0.3, 1.2]
licence: CC-BY-3.0
attribution: "Kator Legaz"
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/KatorLegaz.sh3f
  path: katorlegaz/utility-shelving/utility-shelving.obj
  up: y
  size: [0.6, 0.3, 1.2]
  licence: CC-BY-3.0
  creator: "Kator Legaz (Shelves, Sweet Home 3D catalogue KatorLegaz.sh3f)"
furniture:
  kind: shelf
  model: "Kator Legaz#utility-shelving"
  against_wall: true
