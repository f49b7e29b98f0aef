name: table-coffee-iron
roles: ["furniture"]
description: "Coffee table (Living room), the catalogue's table_wood_and_iron; unseen by every pair."
dimensions: [1.214, 0.759, 0.503]
licence: CC-BY-3.0
attribution: "Scopia"
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/Scopia.sh3f
  path: scopia/table_wood_and_iron/table_wood_and_iron.obj
  up: y
  size: [1.214, 0.759, 0.503]
  licence: CC-BY-3.0
  creator: "Scopia (Coffee table, Sweet Home 3D catalogue Scopia.sh3f)"
furniture:
  kind: table
  model: "Scopia#table_wood_and_iron"
