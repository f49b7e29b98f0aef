name: chair-kitchen
roles: ["furniture"]
description: "Chair (Living room), the catalogue's kitchenChair; unseen by every pair."
dimensions: [0.43, 0.44, 0.91]
licence: CC-BY-3.0
attribution: "Cisco336"
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/BlendSwap-CC-BY.sh3f
  path: blendswap-cc-by/kitchenChair/kitchenChair.obj
  up: y
  size: [0.43, 0.44, 0.91]
  licence: CC-BY-3.0
  creator: "Cisco336 (Chair, Sweet Home 3D catalogue BlendSwap-CC-BY.sh3f)"
furniture:
  kind: chair
  model: "Blend Swap CC-BY#kitchenChair"
