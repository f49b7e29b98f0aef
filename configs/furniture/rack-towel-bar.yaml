name: rack-towel-bar
roles: ["furniture"]
description: "Towel rack (Bathroom), the catalogue's towel3; unseen by every pair."
dimensions: [0.596, 0.0615, 0.0616]
licence: CC0-1.0
attribution: "Wfg5001"
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/BlendSwap-CC-0.sh3f
  path: blendswap-cc-0/towel3/towel3.obj
  up: y
  size: [0.596, 0.0615, 0.0616]
  licence: CC0-1.0
  creator: "Wfg5001 (Towel rack, Sweet Home 3D catalogue BlendSwap-CC-0.sh3f)"
  materials: ["shower_handle"]
furniture:
  kind: rack
  model: "Blend Swap CC-0#towel3"
  mount: "wall"
  mount_height: 1.2
  bars:
    - {from: [-0.27, -0.02, 0.03], to: [0.27, -0.02, 0.03]}
