name: vehicle-scooter
roles: ["furniture"]
description: "Scooter (Vehicles), the catalogue's scooter; unseen by every pair."
dimensions: [0.987, 1.75, 1.258]
licence: CC-BY-3.0
attribution: "Kator Legaz"
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/KatorLegaz.sh3f
  path: katorlegaz/scooter/scooter.obj
  up: y
  rotation: [-1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, -1.0]
  size: [0.987, 1.75, 1.258]
  licence: CC-BY-3.0
  creator: "Kator Legaz (Scooter, Sweet Home 3D catalogue KatorLegaz.sh3f)"
furniture:
  kind: vehicle
  model: "Kator Legaz#scooter"
