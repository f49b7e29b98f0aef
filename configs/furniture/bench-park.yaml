name: bench-park
roles: ["furniture"]
description: "Bench (Exterior), the catalogue's bench; unseen by every pair."
dimensions: [1.701, 0.459, 0.508]
licence: CC0-1.0
attribution: "Ulanbek"
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/BlendSwap-CC-0.sh3f
  path: blendswap-cc-0/bench/bench.obj
  up: y
  size: [1.701, 0.459, 0.508]
  licence: CC0-1.0
  creator: "Ulanbek (Bench, Sweet Home 3D catalogue BlendSwap-CC-0.sh3f)"
furniture:
  kind: bench
  model: "Blend Swap CC-0#bench"
