name: desk-biurko
roles: ["furniture"]
description: "Desk (Office), the catalogue's biurko3; unseen by every pair."
dimensions: [1.201, 0.602, 0.72]
licence: CC-BY-3.0
attribution: "Hilux"
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/BlendSwap-CC-BY.sh3f
  path: blendswap-cc-by/biurko3/biurko3.obj
  up: y
  size: [1.201, 0.602, 0.72]
  licence: CC-BY-3.0
  creator: "Hilux (Desk, Sweet Home 3D catalogue BlendSwap-CC-BY.sh3f)"
furniture:
  kind: desk
  model: "Blend Swap CC-BY#biurko3"
  against_wall: true
