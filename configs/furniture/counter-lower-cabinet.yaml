name: counter-lower-cabinet
roles: ["furniture"]
description: "Lower cabinet (Kitchen), the catalogue's kitchenLowerCabinet; unseen by every pair."
dimensions: [0.976, 0.616, 0.878]
licence: CC-BY-3.0
attribution: "Jay-Artist"
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/BlendSwap-CC-BY.sh3f
  path: blendswap-cc-by/kitchenLowerCabinet/kitchenLowerCabinet.obj
  up: y
  size: [0.976, 0.616, 0.878]
  licence: CC-BY-3.0
  creator: "Jay-Artist (Lower cabinet, Sweet Home 3D catalogue BlendSwap-CC-BY.sh3f)"
furniture:
  kind: counter
  model: "Blend Swap CC-BY#kitchenLowerCabinet"
  against_wall: true
