name: table-coffee
roles: ["furniture"]
description: "Coffee table (Living room), the catalogue's coffeeTable; unseen by every pair."
dimensions: [1.2, 0.701, 0.45]
licence: CC-BY-3.0
attribution: "Nikitron"
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/BlendSwap-CC-BY.sh3f
  path: blendswap-cc-by/coffeeTable/coffeeTable.obj
  up: y
  size: [1.2, 0.701, 0.45]
  licence: CC-BY-3.0
  creator: "Nikitron (Coffee table, Sweet Home 3D catalogue BlendSwap-CC-BY.sh3f)"
furniture:
  kind: table
  model: "Blend Swap CC-BY#coffeeTable"
