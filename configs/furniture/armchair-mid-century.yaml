name: armchair-mid-century
roles: ["furniture"]
description: "Armchair (Living room), the catalogue's mid-century-chair; unseen by every pair."
dimensions: [0.735, 0.844, 0.8]
licence: CC-BY-3.0
attribution: "Kator Legaz"
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/KatorLegaz.sh3f
  path: katorlegaz/mid-century-chair/mid-century-chair.obj
  up: y
  size: [0.735, 0.844, 0.8]
  licence: CC-BY-3.0
  creator: "Kator Legaz (Armchair, Sweet Home 3D catalogue KatorLegaz.sh3f)"
furniture:
  kind: armchair
  model: "Kator Legaz#mid-century-chair"
