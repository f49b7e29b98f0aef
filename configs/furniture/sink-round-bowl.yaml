name: sink-round-bowl
roles: ["furniture"]
description: "Washbasin (Bathroom), the catalogue's bathroom3; unseen by every pair."
dimensions: [0.719, 0.403, 0.484]
licence: CC-BY-3.0
attribution: "Scopia"
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/Scopia.sh3f
  path: scopia/bathroom3/bathroom3.obj
  up: y
  size: [0.719, 0.403, 0.484]
  licence: CC-BY-3.0
  creator: "Scopia (Washbasin, Sweet Home 3D catalogue Scopia.sh3f)"
furniture:
  kind: sink
  model: "Scopia#bathroom3"
  mount: "wall"
  mount_height: 0.42
  basin: {min: [-0.22, -0.1, 0.16], max: [-0.02, 0.1, 0.35], outlet: [-0.033, 0.09, 0.4]}
