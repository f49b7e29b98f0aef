name: tv-remote
roles: ["query"]
description: "TV remote control lying flat."
dimensions: [0.045, 0.18, 0.017]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  voxel: 0.0005
  color: [30, 30, 30]
  shape: {"box": {"size": [0.045, 0.18, 0.017], "center": [0, 0, 0.0085], "round": 0.005}}
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/Scopia.sh3f
  path: scopia/tv-remote-control/tv-remote-control.obj
  up: y
  size: [0.0450, 0.1800, 0.0170]
  licence: CC-BY-3.0
  creator: "Scopia (TV remote control, Sweet Home 3D catalogue Scopia.sh3f)"
