name: vehicle-bicycle
roles: ["furniture"]
description: "Bicycle (Vehicles), the catalogue's bicycle; unseen by every pair."
dimensions: [0.46, 1.492, 0.843]
licence: CC-BY-3.0
attribution: "Scopia"
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/Scopia.sh3f
  path: scopia/bicycle/bicycle.obj
  up: y
  size: [0.46, 1.492, 0.843]
  licence: CC-BY-3.0
  creator: "Scopia (Bicycle, Sweet Home 3D catalogue Scopia.sh3f)"
furniture:
  kind: vehicle
  model: "Scopia#bicycle"
