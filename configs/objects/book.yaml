name: book
roles: ["query"]
description: "Closed hardback book lying flat."
dimensions: [0.281, 0.184, 0.024]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [120, 30, 40]
  shape: {"box": {"size": [0.281, 0.184, 0.024], "center": [0, 0, 0.012]}}
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/BlendSwap-CC-BY.sh3f
  path: blendswap-cc-by/book/book.obj
  up: y
  size: [0.2810, 0.1840, 0.0240]
  licence: CC-BY-3.0
  creator: "Jay-Artist (Book, Sweet Home 3D catalogue BlendSwap-CC-BY.sh3f)"
