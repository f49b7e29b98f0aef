name: counter-island
roles: ["furniture"]
description: "Island (Kitchen), the catalogue's kitchenIsland; unseen by every pair."
dimensions: [0.939, 0.699, 0.831]
licence: CC-BY-3.0
attribution: "Jay-Artist"
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/BlendSwap-CC-BY.sh3f
  path: blendswap-cc-by/kitchenIsland/kitchenIsland.obj
  up: y
  size: [0.939, 0.699, 0.831]
  licence: CC-BY-3.0
  creator: "Jay-Artist (Island, Sweet Home 3D catalogue BlendSwap-CC-BY.sh3f)"
furniture:
  kind: counter
  model: "Blend Swap CC-BY#kitchenIsland"
