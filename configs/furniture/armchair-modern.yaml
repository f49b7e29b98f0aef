name: armchair-modern
roles: ["furniture"]
description: "Armchair (Living room), the catalogue's modernArmchair; unseen by every pair."
dimensions: [0.773, 0.849, 0.865]
licence: CC0-1.0
attribution: "Dreadbwai"
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/BlendSwap-CC-0.sh3f
  path: blendswap-cc-0/modernArmchair/modernArmchair.obj
  up: y
  size: [0.773, 0.849, 0.865]
  licence: CC0-1.0
  creator: "Dreadbwai (Armchair, Sweet Home 3D catalogue BlendSwap-CC-0.sh3f)"
furniture:
  kind: armchair
  model: "Blend Swap CC-0#modernArmchair"
