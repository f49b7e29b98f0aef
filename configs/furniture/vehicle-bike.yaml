name: vehicle-bike
roles: ["furniture"]
description: "Bike (Vehicles), the catalogue's bike; unseen by every pair."
dimensions: [0.407, 1.163, 0.765]
licence: CC-BY-3.0
attribution: "Rodrigoalves123"
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/BlendSwap-CC-BY.sh3f
  path: blendswap-cc-by/bike/bike.obj
  up: y
  size: [0.407, 1.163, 0.765]
  licence: CC-BY-3.0
  creator: "Rodrigoalves123 (Bike, Sweet Home 3D catalogue BlendSwap-CC-BY.sh3f)"
furniture:
  kind: vehicle
  model: "Blend Swap CC-BY#bike"
