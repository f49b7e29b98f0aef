name: stool-bar
roles: ["furniture"]
description: "Stool (Kitchen), the catalogue's stool; unseen by every pair."
dimensions: [0.53, 0.521, 0.98]
licence: CC0-1.0
attribution: "Redsymbzone"
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/BlendSwap-CC-0.sh3f
  path: blendswap-cc-0/stool/stool.obj
  up: y
  size: [0.53, 0.521, 0.98]
  licence: CC0-1.0
  creator: "Redsymbzone (Stool, Sweet Home 3D catalogue BlendSwap-CC-0.sh3f)"
furniture:
  kind: stool
  model: "Blend Swap CC-0#stool"
