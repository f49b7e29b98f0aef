name: rack-wall-hooks
roles: ["furniture"]
description: "Wall hanger (Miscellaneous), the catalogue's wall-hanger; unseen by every pair."
dimensions: [0.45, 0.061, 0.079]
licence: CC-BY-3.0
attribution: "Scopia"
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/Scopia.sh3f
  path: scopia/wall-hanger/wall-hanger.obj
  up: y
  size: [0.45, 0.061, 0.079]
  licence: CC-BY-3.0
  creator: "Scopia (Wall hanger, Sweet Home 3D catalogue Scopia.sh3f)"
furniture:
  kind: rack
  model: "Scopia#wall-hanger"
  mount: "wall"
  mount_height: 1.55
  bars:
    - {from: [-0.17, -0.025, 0.005], to: [-0.17, 0.01, 0.005]}
    - {from: [-0.055, -0.025, 0.005], to: [-0.055, 0.01, 0.005]}
    - {from: [0.055, -0.025, 0.005], to: [0.055, 0.01, 0.005]}
    - {from: [0.17, -0.025, 0.005], to: [0.17, 0.01, 0.005]}
