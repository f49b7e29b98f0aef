name: bench-concrete
roles: ["furniture"]
description: "Concrete bench (Exterior), the catalogue's concrete-bench; unseen by every pair."
dimensions: [1.423, 0.6, 0.729]
licence: CC-BY-3.0
attribution: "Kator Legaz"
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/KatorLegaz.sh3f
  path: katorlegaz/concrete-bench/concrete-bench.obj
  up: y
  size: [1.423, 0.6, 0.729]
  licence: CC-BY-3.0
  creator: "Kator Legaz (Concrete bench, Sweet Home 3D catalogue KatorLegaz.sh3f)"
furniture:
  kind: bench
  model: "Kator Legaz#concrete-bench"
