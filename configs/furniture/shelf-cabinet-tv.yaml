name: shelf-cabinet-tv
roles: ["furniture"]
description: "Television cabinet (Living room), the catalogue's televisionCabinet; unseen by every pair."
dimensions: [1.354, 0.693, 1.6]
licence: CC0-1.0
attribution: "Niebieski"
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/BlendSwap-CC-0.sh3f
  path: blendswap-cc-0/televisionCabinet/televisionCabinet.obj
  up: y
  size: [1.354, 0.693, 1.6]
  licence: CC0-1.0
  creator: "Niebieski (Television cabinet, Sweet Home 3D catalogue BlendSwap-CC-0.sh3f)"
furniture:
  kind: shelf
  model: "Blend Swap CC-0#televisionCabinet"
  against_wall: true
