name: bed-double
roles: ["furniture"]
description: "Bed (Bedroom), the catalogue's bed2; unseen by every pair."
dimensions: [1.447, 2.137, 1.077]
licence: CC0-1.0
attribution: "Blend Swap"
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/BlendSwap-CC-0.sh3f
  path: blendswap-cc-0/bed2/bed2.obj
  up: y
  size: [1.447, 2.137, 1.077]
  licence: CC0-1.0
  creator: "Blend Swap (Bed, Sweet Home 3D catalogue BlendSwap-CC-0.sh3f)"
furniture:
  kind: bed
  model: "Blend Swap CC-0#bed2"
  against_wall: true
