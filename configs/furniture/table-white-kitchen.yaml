name: table-white-kitchen
roles: ["furniture"]
description: "Table (Living room), the catalogue's white_kitchen_table; unseen by every pair."
dimensions: [1.1, 0.701, 0.75]
licence: CC-BY-3.0
attribution: "Scopia"
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/Scopia.sh3f
  path: scopia/white_kitchen_table/white_kitchen_table.obj
  up: y
  size: [1.1, 0.701, 0.75]
  licence: CC-BY-3.0
  creator: "Scopia (Table, Sweet Home 3D catalogue Scopia.sh3f)"
furniture:
  kind: table
  model: "Scopia#white_kitchen_table"
