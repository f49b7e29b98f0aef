name: lamp
roles: ["query"]
description: "Table lamp with a shade."
dimensions: [0.244, 0.244, 0.4]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [230, 220, 190]
  shape: {"union": [{"cylinder": {"radius": 0.08, "height": 0.025, "center": [0, 0, 0.0125]}}, {"cylinder": {"radius": 0.01, "height": 0.25, "center": [0, 0, 0.125]}}, {"difference": [{"cone": {"radius_bottom": 0.122, "radius_top": 0.07, "height": 0.15, "center": [0, 0, 0.325]}}, {"cone": {"radius_bottom": 0.118, "radius_top": 0.066, "height": 0.15, "center": [0, 0, 0.325]}}]}]}
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/BlendSwap-CC-0.sh3f
  path: blendswap-cc-0/desklamp/desklamp.obj
  up: y
  size: [0.2440, 0.2440, 0.4000]
  licence: CC0-1.0
  creator: "ColdShiverGames (Desk lamp, Sweet Home 3D catalogue BlendSwap-CC-0.sh3f)"
