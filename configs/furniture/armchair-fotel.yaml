name: armchair-fotel
roles: ["furniture"]
description: "Armchair (Living room), the catalogue's fotel; unseen by every pair."
dimensions: [0.735, 0.611, 0.697]
licence: CC-BY-3.0
attribution: "TripleJ"
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/BlendSwap-CC-BY.sh3f
  path: blendswap-cc-by/fotel/fotel.obj
  up: y
  size: [0.735, 0.611, 0.697]
  licence: CC-BY-3.0
  creator: "TripleJ (Armchair, Sweet Home 3D catalogue BlendSwap-CC-BY.sh3f)"
furniture:
  kind: armchair
  model: "Blend Swap CC-BY#fotel"
