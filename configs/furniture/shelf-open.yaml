name: shelf-open
roles: ["furniture"]
description: "Shelves (Living room), the catalogue's shelves; unseen by every pair."
dimensions: [0.79, 0.394, 0.79]
licence: CC0-1.0
attribution: "jclevet.net"
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/BlendSwap-CC-0.sh3f
  path: blendswap-cc-0/shelves/shelves.obj
  up: y
  size: [0.79, 0.394, 0.79]
  licence: CC0-1.0
  creator: "jclevet.net (Shelves, Sweet Home 3D catalogue BlendSwap-CC-0.sh3f)"
furniture:
  kind: shelf
  model: "Blend Swap CC-0#shelves"
  against_wall: true
