name: drill
roles: ["query"]
description: "Cordless drill standing on its battery."
dimensions: [0.069, 0.27, 0.24]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [30, 120, 60]
  shape: {"union": [{"box": {"size": [0.069, 0.2, 0.08], "center": [0, 0, 0.2], "round": 0.01}}, {"cylinder": {"radius": 0.015, "height": 0.07, "center": [0, 0.135, 0.2], "rotate": [90, 0, 0]}}, {"box": {"size": [0.05, 0.06, 0.15], "center": [0, -0.03, 0.1]}}, {"box": {"size": [0.069, 0.1, 0.04], "center": [0, -0.02, 0.02], "round": 0.005}}]}
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/Scopia.sh3f
  path: scopia/perceuse-electrique/perceuse-electrique.obj
  up: y
  size: [0.0690, 0.2700, 0.2590]
  licence: CC-BY-3.0
  creator: "Scopia (Drill, Sweet Home 3D catalogue Scopia.sh3f)"
