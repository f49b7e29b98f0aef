name: chair-thonet
roles: ["furniture"]
description: "Chair (Living room), the catalogue's thonet; unseen by every pair."
dimensions: [0.547, 0.577, 0.754]
licence: CC0-1.0
attribution: "JoelEapen"
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/BlendSwap-CC-0.sh3f
  path: blendswap-cc-0/thonet/thonet.obj
  up: y
  size: [0.547, 0.577, 0.754]
  licence: CC0-1.0
  creator: "JoelEapen (Chair, Sweet Home 3D catalogue BlendSwap-CC-0.sh3f)"
furniture:
  kind: chair
  model: "Blend Swap CC-0#thonet"
