name: plant
roles: ["query"]
description: "Small potted plant."
dimensions: [0.266, 0.266, 0.23]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [60, 140, 60]
  shape: {"union": [{"cone": {"radius_bottom": 0.07, "radius_top": 0.09, "height": 0.13, "center": [0, 0, 0.065]}}, {"ellipsoid": {"radii": [0.133, 0.133, 0.07], "center": [0, 0, 0.16]}}]}
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/BlendSwap-CC-0.sh3f
  path: blendswap-cc-0/littlePlant/littlePlant.obj
  up: y
  size: [0.2660, 0.2660, 0.2320]
  licence: CC0-1.0
  creator: "Rameshrj (Little plant, Sweet Home 3D catalogue BlendSwap-CC-0.sh3f)"
