name: chair-plastic
roles: ["furniture"]
description: "Chair (Living room), the catalogue's plasticChair; unseen by every pair."
dimensions: [0.444, 0.584, 0.82]
licence: CC0-1.0
attribution: "exL"
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/BlendSwap-CC-0.sh3f
  path: blendswap-cc-0/plasticChair/plasticChair.obj
  up: y
  size: [0.444, 0.584, 0.82]
  licence: CC0-1.0
  creator: "exL (Chair, Sweet Home 3D catalogue BlendSwap-CC-0.sh3f)"
furniture:
  kind: chair
  model: "Blend Swap CC-0#plasticChair"
