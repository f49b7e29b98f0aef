name: football
roles: ["query"]
description: "Football (soccer ball)."
dimensions: [0.22, 0.22, 0.22]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [240, 240, 240]
  shape: {"sphere": {"radius": 0.11, "center": [0, 0, 0.11]}}
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/BlendSwap-CC-BY.sh3f
  path: blendswap-cc-by/ballonFoot/ballonFoot.obj
  up: y
  size: [0.2200, 0.2200, 0.2200]
  licence: CC-BY-3.0
  creator: "DooL (Soccer ball, Sweet Home 3D catalogue BlendSwap-CC-BY.sh3f)"
