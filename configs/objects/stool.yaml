name: stool
roles: ["query", "scene"]
description: "Four-legged stool with a round seat."
dimensions: [0.36, 0.36, 0.45]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [150, 100, 60]
  shape: {"union": [{"cylinder": {"radius": 0.18, "height": 0.04, "center": [0, 0, 0.43]}}, {"cylinder": {"radius": 0.015, "height": 0.43, "center": [-0.11, -0.11, 0.215]}}, {"cylinder": {"radius": 0.015, "height": 0.43, "center": [-0.11, 0.11, 0.215]}}, {"cylinder": {"radius": 0.015, "height": 0.43, "center": [0.11, -0.11, 0.215]}}, {"cylinder": {"radius": 0.015, "height": 0.43, "center": [0.11, 0.11, 0.215]}}]}
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/BlendSwap-CC-BY.sh3f
  path: blendswap-cc-by/green_stool/green_stool.obj
  up: y
  size: [0.429, 0.429, 0.460]
  licence: CC-BY-3.0
  creator: "Dalenryder (Green stool, Sweet Home 3D catalogue BlendSwap-CC-BY.sh3f)"
