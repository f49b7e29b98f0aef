name: stool-silla
roles: ["furniture"]
description: "Stool (Kitchen), the catalogue's silla2; unseen by every pair."
dimensions: [0.326, 0.311, 0.788]
licence: CC0-1.0
attribution: "Starkblend"
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/BlendSwap-CC-0.sh3f
  path: blendswap-cc-0/silla2/silla2.obj
  up: y
  size: [0.326, 0.311, 0.788]
  licence: CC0-1.0
  creator: "Starkblend (Stool, Sweet Home 3D catalogue BlendSwap-CC-0.sh3f)"
furniture:
  kind: stool
  model: "Blend Swap CC-0#silla2"
