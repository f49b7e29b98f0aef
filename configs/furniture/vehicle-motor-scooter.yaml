name: vehicle-motor-scooter
roles: ["furniture"]
description: "Scooter (Vehicles), the catalogue's scooter2; unseen by every pair."
dimensions: [0.764, 1.731, 1.208]
licence: CC-BY-3.0
attribution: "Scopia"
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/Scopia.sh3f
  path: scopia/scooter2/scooter2.obj
  up: y
  size: [0.764, 1.731, 1.208]
  licence: CC-BY-3.0
  creator: "Scopia (Scooter, Sweet Home 3D catalogue Scopia.sh3f)"
furniture:
  kind: vehicle
  model: "Scopia#scooter2"
