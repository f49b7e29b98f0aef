name: sink-washbasin
roles: ["furniture"]
description: "Washbasin (Bathroom), the catalogue's washbasin; unseen by every pair."
dimensions: [0.564, 0.457, 0.931]
licence: CC0-1.0
attribution: "Nhumrod"
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/BlendSwap-CC-0.sh3f
  path: blendswap-cc-0/washbasin/washbasin.obj
  up: y
  size: [0.564, 0.457, 0.931]
  licence: CC0-1.0
  creator: "Nhumrod (Washbasin, Sweet Home 3D catalogue BlendSwap-CC-0.sh3f)"
furniture:
  kind: sink
  model: "Blend Swap CC-0#washbasin"
  against_wall: true
  basin: {min: [-0.2, -0.15, 0.65], max: [0.2, 0.12, 0.76], outlet: [0.0, 0.087, 0.86]}
