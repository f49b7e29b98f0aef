name: hammer
roles: ["query"]
description: "Claw hammer lying flat."
dimensions: [0.323, 0.129, 0.033]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [120, 80, 40]
  shape: {"union": [{"box": {"size": [0.3, 0.028, 0.025], "center": [0, 0, 0.0165]}}, {"box": {"size": [0.03, 0.129, 0.033], "center": [0.158, 0, 0.0165]}}]}
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/Scopia.sh3f
  path: scopia/marteau/marteau.obj
  up: y
  size: [0.3460, 0.1290, 0.0330]
  licence: CC-BY-3.0
  creator: "Scopia (Hammer, Sweet Home 3D catalogue Scopia.sh3f)"
