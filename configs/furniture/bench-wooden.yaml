name: bench-wooden
roles: ["furniture"]
description: "Bench (Living room), the catalogue's bench; unseen by every pair."
dimensions: [1.182, 0.452, 0.45]
licence: CC-BY-3.0
attribution: "Kator Legaz"
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/KatorLegaz.sh3f
  path: katorlegaz/bench/bench.obj
  up: y
  size: [1.182, 0.452, 0.45]
  licence: CC-BY-3.0
  creator: "Kator Legaz (Bench, Sweet Home 3D catalogue KatorLegaz.sh3f)"
furniture:
  kind: bench
  model: "Kator Legaz#bench"
