name: sink-vanity-bowl
roles: ["furniture"]
description: "Washbasin (Bathroom), the catalogue's bathroom1; unseen by every pair."
dimensions: [0.732, 0.779, 1.727]
licence: CC-BY-3.0
attribution: "Scopia"
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/Scopia.sh3f
  path: scopia/bathroom1/bathroom1.obj
  up: y
  size: [0.732, 0.779, 1.727]
  licence: CC-BY-3.0
  creator: "Scopia (Washbasin, Sweet Home 3D catalogue Scopia.sh3f)"
furniture:
  kind: sink
  model: "Scopia#bathroom1"
  mount: "wall"
  mount_height: 0.35
  basin: {min: [-0.18, -0.2, 0.21], max: [0.18, 0.12, 0.42], outlet: [0.0, 0.07, 0.464]}
