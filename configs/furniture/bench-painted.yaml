name: bench-painted
roles: ["furniture"]
description: "Painted bench (Exterior), the catalogue's painted-bench; unseen by every pair."
dimensions: [1.426, 0.518, 0.8]
licence: CC-BY-3.0
attribution: "Kator Legaz"
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/KatorLegaz.sh3f
  path: katorlegaz/painted-bench/painted-bench.obj
  up: y
  size: [1.426, 0.518, 0.8]
  licence: CC-BY-3.0
  creator: "Kator Legaz (Painted bench, Sweet Home 3D catalogue KatorLegaz.sh3f)"
furniture:
  kind: bench
  model: "Kator Legaz#painted-bench"
