name: sofa-three-seat
roles: ["furniture"]
description: "Sofa (Living room), the catalogue's sofa3; unseen by every pair."
dimensions: [2.042, 0.769, 0.8]
licence: CC-BY-3.0
attribution: "3dModeling"
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/BlendSwap-CC-BY.sh3f
  path: blendswap-cc-by/sofa3/sofa3.obj
  up: y
  size: [2.042, 0.769, 0.8]
  licence: CC-BY-3.0
  creator: "3dModeling (Sofa, Sweet Home 3D catalogue BlendSwap-CC-BY.sh3f)"
furniture:
  kind: sofa
  model: "Blend Swap CC-BY#sofa3"
  against_wall: true
