name: laptop
roles: ["query"]
description: "Open laptop."
dimensions: [0.339, 0.253, 0.266]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [160, 160, 165]
  shape: {"union": [{"box": {"size": [0.339, 0.253, 0.02], "center": [0, 0, 0.01]}}, {"box": {"size": [0.339, 0.01, 0.246], "center": [0, -0.1215, 0.143]}}]}
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/BlendSwap-CC-BY.sh3f
  path: blendswap-cc-by/laptop/laptop.obj
  up: y
  size: [0.3390, 0.2530, 0.2660]
  licence: CC-BY-3.0
  creator: "Mayollo (Laptop, Sweet Home 3D catalogue BlendSwap-CC-BY.sh3f)"
