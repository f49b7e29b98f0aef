name: sofa-mid-century
roles: ["furniture"]
description: "Sofa (Living room), the catalogue's mid-century-sofa; unseen by every pair."
dimensions: [1.99, 0.84, 0.8]
licence: CC-BY-3.0
attribution: "Kator Legaz"
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/KatorLegaz.sh3f
  path: katorlegaz/mid-century-sofa/mid-century-sofa.obj
  up: y
  size: [1.99, 0.84, 0.8]
  licence: CC-BY-3.0
  creator: "Kator Legaz (Sofa, Sweet Home 3D catalogue KatorLegaz.sh3f)"
furniture:
  kind: sofa
  model: "Kator Legaz#mid-century-sofa"
  against_wall: true
