name: armchair-club
roles: ["furniture"]
description: "Armchair (Living room), the catalogue's armchair1; unseen by every pair."
dimensions: [1.005, 0.882, 0.8]
licence: CC-BY-3.0
attribution: "Aymanslman"
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/BlendSwap-CC-BY.sh3f
  path: blendswap-cc-by/armchair1/armchair1.obj
  up: y
  size: [1.005, 0.882, 0.8]
  licence: CC-BY-3.0
  creator: "Aymanslman (Armchair, Sweet Home 3D catalogue BlendSwap-CC-BY.sh3f)"
furniture:
  kind: armchair
  model: "Blend Swap CC-BY#armchair1"
