name: rack-railing
roles: ["furniture"]
description: "Pedestrian railing (Exterior), the catalogue's pedestrianRailing1; unseen by every pair."
dimensions: [2.081, 0.048, 1.039]
licence: CC0-1.0
attribution: "Colkaih"
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/BlendSwap-CC-0.sh3f
  path: blendswap-cc-0/pedestrianRailing1/pedestrianRailing1.obj
  up: y
  size: [2.081, 0.048, 1.039]
  licence: CC0-1.0
  creator: "Colkaih (Pedestrian railing, Sweet Home 3D catalogue BlendSwap-CC-0.sh3f)"
furniture:
  kind: rack
  model: "Blend Swap CC-0#pedestrianRailing1"
  bars:
    - {from: [-0.85, 0.0, 0.84], to: [0.85, 0.0, 0.84]}
