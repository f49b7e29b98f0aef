name: sofa-couch
roles: ["furniture"]
description: "Couch (Living room), the catalogue's couch; unseen by every pair."
dimensions: [2.074, 0.876, 0.856]
licence: CC0-1.0
attribution: "TowerCG"
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/BlendSwap-CC-0.sh3f
  path: blendswap-cc-0/couch/couch.obj
  up: y
  size: [2.074, 0.876, 0.856]
  licence: CC0-1.0
  creator: "TowerCG (Couch, Sweet Home 3D catalogue BlendSwap-CC-0.sh3f)"
furniture:
  kind: sofa
  model: "Blend Swap CC-0#couch"
  against_wall: true
