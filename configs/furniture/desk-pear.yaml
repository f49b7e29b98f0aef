name: desk-pear
roles: ["furniture"]
description: "Wooden table (Office), the catalogue's wooden_office_pear_table_rect; unseen by every pair."
dimensions: [1.6, 0.8, 0.754]
licence: CC-BY-3.0
attribution: "Scopia"
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/Scopia.sh3f
  path: scopia/wooden_office_pear_table_rect/wooden_office_pear_table_rect.obj
  up: y
  size: [1.6, 0.8, 0.754]
  licence: CC-BY-3.0
  creator: "Scopia (Wooden table, Sweet Home 3D catalogue Scopia.sh3f)"
furniture:
  kind: desk
  model: "Scopia#wooden_office_pear_table_rect"
  against_wall: true
