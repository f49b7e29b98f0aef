name: chair
roles: ["query"]
description: "Dining chair with a backrest."
dimensions: [0.45, 0.45, 0.87]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [140, 90, 50]
  shape: {"union": [{"box": {"size": [0.45, 0.45, 0.04], "center": [0, 0, 0.45]}}, {"box": {"size": [0.04, 0.04, 0.43], "center": [-0.2, -0.2, 0.215]}}, {"box": {"size": [0.04, 0.04, 0.43], "center": [-0.2, 0.2, 0.215]}}, {"box": {"size": [0.04, 0.04, 0.43], "center": [0.2, -0.2, 0.215]}}, {"box": {"size": [0.04, 0.04, 0.43], "center": [0.2, 0.2, 0.215]}}, {"box": {"size": [0.45, 0.04, 0.4], "center": [0, -0.205, 0.67]}}]}
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/BlendSwap-CC-0.sh3f
  path: blendswap-cc-0/chair/chair.obj
  up: y
  size: [0.5130, 0.5310, 0.8000]
  licence: CC0-1.0
  creator: "JeffJeffer (Chair, Sweet Home 3D catalogue BlendSwap-CC-0.sh3f)"
