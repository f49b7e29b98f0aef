name: bin
roles: ["query"]
description: "Round office wastebasket, open top."
dimensions: [0.233, 0.233, 0.35]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [90, 90, 95]
  shape: {"difference": [{"cylinder": {"radius": 0.1165, "height": 0.35, "center": [0, 0, 0.175]}}, {"cylinder": {"radius": 0.1125, "height": 0.35, "center": [0, 0, 0.18]}}]}
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/BlendSwap-CC-0.sh3f
  path: blendswap-cc-0/dustbin/dustbin.obj
  up: y
  size: [0.2330, 0.2330, 0.3500]
  licence: CC0-1.0
  creator: "Ndakasha (Dustbin, Sweet Home 3D catalogue BlendSwap-CC-0.sh3f)"
