name: bed-textured
roles: ["furniture"]
description: "Bed (Bedroom), the catalogue's bedWithTexture; unseen by every pair."
dimensions: [1.98, 2.2636, 0.765]
licence: CC0-1.0
attribution: "Nhumrod"
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/BlendSwap-CC-0.sh3f
  path: blendswap-cc-0/bedWithTexture/bedWithTexture.obj
  up: y
  size: [1.98, 2.2636, 0.765]
  licence: CC0-1.0
  creator: "Nhumrod (Bed, Sweet Home 3D catalogue BlendSwap-CC-0.sh3f)"
furniture:
  kind: bed
  model: "Blend Swap CC-0#bedWithTexture"
  against_wall: true
