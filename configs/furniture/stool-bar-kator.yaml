name: stool-bar-kator
roles: ["furniture"]
description: "Bar stool (Living room), the catalogue's bar-stool; unseen by every pair."
dimensions: [0.532, 0.593, 1.1]
licence: CC-BY-3.0
attribution: "Kator Legaz"
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/KatorLegaz.sh3f
  path: katorlegaz/bar-stool/bar-stool.obj
  up: y
  size: [0.532, 0.593, 1.1]
  licence: CC-BY-3.0
  creator: "Kator Legaz (Bar stool, Sweet Home 3D catalogue KatorLegaz.sh3f)"
furniture:
  kind: stool
  model: "Kator Legaz#bar-stool"
