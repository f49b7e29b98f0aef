name: toaster
roles: ["query"]
description: "Two-slot toaster."
dimensions: [0.27, 0.155, 0.174]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [200, 200, 205]
  shape: {"difference": [{"box": {"size": [0.27, 0.155, 0.174], "center": [0, 0, 0.087], "round": 0.015}}, {"box": {"size": [0.15, 0.03, 0.12], "center": [0, -0.03, 0.15]}}, {"box": {"size": [0.15, 0.03, 0.12], "center": [0, 0.03, 0.15]}}]}
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/Scopia.sh3f
  path: scopia/toaster/toaster.obj
  up: y
  size: [0.2700, 0.1550, 0.1740]
  licence: CC-BY-3.0
  creator: "Scopia (Toaster, Sweet Home 3D catalogue Scopia.sh3f)"
