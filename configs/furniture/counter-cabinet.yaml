name: counter-cabinet
roles: ["furniture"]
description: "Lower cabinet (Kitchen), the catalogue's lowerCabinet; unseen by every pair."
dimensions: [0.6, 0.612, 0.885]
licence: CC0-1.0
attribution: "Vladoffsky"
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/BlendSwap-CC-0.sh3f
  path: blendswap-cc-0/lowerCabinet/lowerCabinet.obj
  up: y
  size: [0.6, 0.612, 0.885]
  licence: CC0-1.0
  creator: "Vladoffsky (Lower cabinet, Sweet Home 3D catalogue BlendSwap-CC-0.sh3f)"
furniture:
  kind: counter
  model: "Blend Swap CC-0#lowerCabinet"
  against_wall: true
