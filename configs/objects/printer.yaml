name: printer
roles: ["query"]
description: "Inkjet printer."
dimensions: [0.446, 0.332, 0.189]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [60, 60, 65]
  shape: {"box": {"size": [0.446, 0.332, 0.189], "center": [0, 0, 0.0945], "round": 0.01}}
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/Scopia.sh3f
  path: scopia/inkjet_and_scanner_printer/inkjet_and_scanner_printer.obj
  up: y
  size: [0.4460, 0.3320, 0.1890]
  licence: CC-BY-3.0
  creator: "Scopia (Inkjet printer and scanner, Sweet Home 3D catalogue Scopia.sh3f)"
