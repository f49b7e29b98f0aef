name: table-round
roles: ["furniture"]
description: "Round table (Living room), the catalogue's round-table; unseen by every pair."
dimensions: [1.1, 1.1, 0.757]
licence: CC-BY-3.0
attribution: "Scopia"
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/Scopia.sh3f
  path: scopia/round-table/round-table.obj
  up: y
  size: [1.1, 1.1, 0.757]
  licence: CC-BY-3.0
  creator: "Scopia (Round table, Sweet Home 3D catalogue Scopia.sh3f)"
furniture:
  kind: table
  model: "Scopia#round-table"
