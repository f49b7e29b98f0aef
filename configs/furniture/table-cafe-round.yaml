name: table-cafe-round
roles: ["furniture"]
description: "Round table (Living room), the catalogue's cafe_set_mota_table; unseen by every pair."
dimensions: [0.622, 0.622, 0.7397]
licence: CC-BY-3.0
attribution: "Voodoc"
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/BlendSwap-CC-BY.sh3f
  path: blendswap-cc-by/cafe_set_mota_table/cafe_set_mota_table.obj
  up: y
  size: [0.622, 0.622, 0.7397]
  licence: CC-BY-3.0
  creator: "Voodoc (Round table, Sweet Home 3D catalogue BlendSwap-CC-BY.sh3f)"
furniture:
  kind: table
  model: "Blend Swap CC-BY#cafe_set_mota_table"
