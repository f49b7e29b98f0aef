name: rack-railing-bars
roles: ["furniture"]
description: "Pedestrian railing (Exterior), the catalogue's pedestrianRailing2; unseen by every pair."
dimensions: [2.0, 0.05, 1.089]
licence: CC0-1.0
attribution: "Colkaih"
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/BlendSwap-CC-0.sh3f
  path: blendswap-cc-0/pedestrianRailing2/pedestrianRailing2.obj
  up: y
  size: [2.0, 0.05, 1.089]
  licence: CC0-1.0
  creator: "Colkaih (Pedestrian railing, Sweet Home 3D catalogue BlendSwap-CC-0.sh3f)"
furniture:
  kind: rack
  model: "Blend Swap CC-0#pedestrianRailing2"
  bars:
    - {from: [-0.85, 0.0, 0.835], to: [0.85, 0.0, 0.835]}
